#include <doctest/doctest.h>

#include <optional>
#include <random>

#include "stn/base/error.hpp"
#include "stn/io/json_tree.hpp"

using namespace stn;

TEST_CASE("json_tree::parse_json_tree keeps places and the text of numbers") {
  const std::string whole = R"({"x": [1.50, "s", true, null, {"k": -0}]})";
  const auto offset = whole.find('[');
  const auto node = parse_json_tree(whole, offset, whole.size() - 1 - offset);
  REQUIRE(node.kind == JsonNode::Kind::array);
  REQUIRE(node.children.size() == 5);
  CHECK(node.offset == offset);
  CHECK(node.children[0].text == "1.50");
  CHECK(node.children[0].offset == whole.find("1.50"));
  CHECK(node.children[1].text == "s");
  CHECK(node.children[2].text == "true");
  CHECK(node.children[3].kind == JsonNode::Kind::null);
  CHECK(node.children[4].member("k")->text == "0");  // integers come as their value
  CHECK(node.children[4].member("missing") == nullptr);
  CHECK(std::string(node.children[4].what()) == "an object");
  const std::string deep(100, '[');
  CHECK_THROWS_WITH((void)parse_json_tree(deep + std::string(100, ']'), 0, 200, 64),
                    "nested deeper than 64 levels");
}

namespace {

/// The two trees alike, down to every place and text.
bool same_tree(const JsonNode& a, const JsonNode& b) {
  if (a.kind != b.kind || a.text != b.text || a.keys != b.keys || a.offset != b.offset ||
      a.children.size() != b.children.size())
    return false;
  for (std::size_t i = 0; i < a.children.size(); ++i) {
    if (!same_tree(a.children[i], b.children[i])) return false;
  }
  return true;
}

/// A request-like line: flat members of every kind the fast path reads, and now and then a
/// token it leaves to the general parser (escapes, exponents, nesting, other whitespace) or
/// one that is no JSON at all.
std::string random_line(std::mt19937_64& rng) {
  auto pick = [&rng](std::initializer_list<const char*> words) {
    return std::string(words.begin()[rng() % words.size()]);
  };
  auto scalar = [&] {
    return pick({"\"A\"",     "\"a b\"",
                 "\"\"",      "\"x\\\"y\"",
                 "\"a\\tb\"", "\"\xc3\xa9\"",
                 "\"\xff\"",  "0",
                 "-0",        "-12",
                 "007",       "1.50",
                 "-0.25",     "1e3",
                 "2.",        "99999999999999999999999",
                 "true",      "false",
                 "null",      "nul",
                 "tru",       "[]",
                 "{}",        "\"c7\"",
                 "-",         ".5"});
  };
  auto gap = [&] { return pick({"", "", " ", " ", "\t", "  ", "\n"}); };
  std::string line = gap() + "{";
  const auto members = rng() % 5;
  for (std::size_t m = 0; m < members; ++m) {
    if (m > 0) line += gap() + pick({",", ",", ",", ";"});
    line += gap() + pick({"\"op\"", "\"from\"", "\"bounds\"", "\"id\"", "\"\"", "op"}) + gap() +
            pick({":", ":", ":", "="}) + gap();
    if (rng() % 3 == 0) {
      line += "[";
      const auto items = rng() % 3;
      for (std::size_t i = 0; i < items; ++i) line += (i > 0 ? "," + gap() : "") + scalar();
      line += pick({"]", "]", "]", "", "[1]]"});
    } else {
      line += scalar();
    }
  }
  return line + gap() + pick({"}", "}", "}", "}}", "", "} x"}) + gap();
}

}  // namespace

TEST_CASE("json_tree::parse_flat_json_tree builds the general parser's tree, or leaves the line") {
  std::mt19937_64 rng(34);
  std::size_t read = 0;
  JsonNode reused;  // its storage carried from line to line, as a session may
  for (int round = 0; round < 20000; ++round) {
    const auto line = random_line(rng);
    INFO(line);
    std::optional<JsonNode> general;
    try {
      general = parse_json_tree(line, 0, line.size());
    } catch (const Error&) {
    }
    if (!parse_flat_json_tree(line, reused)) continue;
    ++read;
    REQUIRE(general.has_value());  // the fast path never takes what is no JSON
    CHECK(same_tree(reused, *general));
  }
  CHECK(read > 1000);  // the fast path is taken, not always declined
  // The session benchmark's requests all take it.
  JsonNode node;
  for (const std::string line :
       {R"({"op": "add", "id": "s0", "from": "1304", "to": "5192", "bounds": [-63507, -63475]})",
        R"({"op": "remove", "id": "s0"})", R"({"op": "bound", "from": "1", "to": "2"})",
        R"({"op": "push"})", R"({"op": "add", "from": "A", "to": "B", "bounds": [null, 2.5]})"}) {
    CHECK(parse_flat_json_tree(line, node));
    CHECK(same_tree(node, parse_json_tree(line, 0, line.size())));
  }
}
