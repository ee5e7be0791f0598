#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "oracle.hpp"
#include "stn/io/dimacs_reader.hpp"

using namespace stn;

namespace {

std::string dimacs_reader_error_of(const std::string& text) {
  try {
    (void)test::read_dimacs_text(text);
  } catch (const Error& e) {
    return e.located();
  }
  return "no error";
}

}  // namespace

TEST_CASE("dimacs_reader::read_dimacs") {
  SUBCASE("arcs become upper bounds; names and header travel in comments") {
    const auto n =
        test::read_dimacs_text(
            "c a comment\nc name tiny\nc decimals 1\nc origin start\np sp 3 2\nn 1 start\n"
            "a 1 2 15\n\na 2 3\t-5\r\n")
            .network;
    CHECK(n.name == "tiny");
    CHECK(n.decimals == 1);
    REQUIRE(n.timepoints.size() == 3);
    CHECK(n.timepoints.name(0) == "start");
    CHECK(n.timepoints.name(1) == "2");
    CHECK(n.origin == 0);
    REQUIRE(n.constraints.size() == 2);
    CHECK(n.constraints[1].from == 1);
    CHECK(n.constraints[1].to == 2);
    CHECK(n.constraints[1].upper == -5);
    CHECK_FALSE(n.constraints[1].lower.has_value());
  }
  SUBCASE("isolated nodes exist") {
    CHECK(test::read_dimacs_text("p sp 5 0\n").network.timepoints.size() == 5);
  }
}

TEST_CASE("dimacs_reader::errors") {
  CHECK(dimacs_reader_error_of("p sp 3 1\na 1 4 2\n") ==
        "2:5: node 4 is out of range 1..3 (the p line declares 3 nodes)");
  CHECK(dimacs_reader_error_of("p sp 3 1\na 0 1 2\n") ==
        "2:3: node 0 is out of range 1..3 (the p line declares 3 nodes)");
  CHECK(dimacs_reader_error_of("a 1 2 3\n") ==
        "1:1: a line \"a\" before the \"p sp NODES ARCS\" line");
  CHECK(dimacs_reader_error_of("p sp 3 1\np sp 3 1\n") ==
        "2:1: a second p line (the first is on line 1)");
  CHECK(dimacs_reader_error_of("p max 3 1\n") ==
        "1:3: expected \"p sp NODES ARCS\", got problem type \"max\"");
  CHECK(dimacs_reader_error_of("p sp 3\n") == "1:7: expected the number of arcs, got end of line");
  CHECK(dimacs_reader_error_of("p sp 2 1\na 1 2 x\n") ==
        "2:7: expected an integer weight, got \"x\"");
  CHECK(dimacs_reader_error_of("p sp 2 1\na 1 2 1.5\n") ==
        "2:7: expected an integer weight, got \"1.5\"");
#ifdef STN_WIDE_TICKS
  CHECK(dimacs_reader_error_of("p sp 2 1\na 1 2 99999999999999999999\n") == "no error");
  CHECK(dimacs_reader_error_of("p sp 2 1\na 1 2 " + std::string(39, '9') + "\n") ==
        "2:7: weight " + std::string(39, '9') + " does not fit in 128-bit ticks");
#else
  CHECK_THROWS_AS((void)dimacs_reader_error_of("p sp 2 1\na 1 2 99999999999999999999\n"),
                  WiderTicksNeeded);
  CHECK_THROWS_AS((void)dimacs_reader_error_of("p sp 2 1\na 1 2 -9223372036854775808\n"),
                  WiderTicksNeeded);
#endif
  CHECK(dimacs_reader_error_of("p sp 2 1\na 1 2 3 4\n") ==
        "2:9: unexpected \"4\" at the end of the line");
  CHECK(dimacs_reader_error_of("p sp 2 5\na 1 2 3\n") ==
        "1:1: the p line declares 5 arcs, the file has 1");
  CHECK(dimacs_reader_error_of("p sp 2 0\nx 1\n") ==
        "2:1: unknown line type \"x\" (expected c, p, n or a)");
  CHECK(dimacs_reader_error_of("p sp 2 0\nn 1 a\nn 2 a\n") ==
        "3:1: two nodes are named \"a\": node 1 (line 2) and node 2 (line 3)");
  CHECK(dimacs_reader_error_of("c only a comment\n") == "2:1: no \"p sp NODES ARCS\" line");
  CHECK(dimacs_reader_error_of("p sp 3 0\nn 1 2\n") ==
        "2:1: two nodes are named \"2\": node 2 (by its number) and node 1 (line 2)");
  CHECK(dimacs_reader_error_of("p sp 3 0\nn 1 2\nn 2 x\n") ==
        "no error");  // node 2 is named x: "2" is free
  CHECK(dimacs_reader_error_of("p sp 2000000 0\n") ==
        "1:14: the p line declares 2000000 nodes for 0 arcs: past 1048576 nodes, stn wants at "
        "least one arc "
        "per four nodes");
  // A count of arcs that the file's bytes cannot hold does not let millions of nodes through
  // (it named them all before the count was found wrong: seconds, and under the sanitizers a
  // fuzzer's timeout).
  CHECK(dimacs_reader_error_of("p sp 77737717 735777777777\n") ==
        "1:15: the p line declares 77737717 nodes for 735777777777 arcs (a file of 27 bytes "
        "holds at most 3): past 1048576 nodes, stn wants at least one arc per four nodes");
  // Bytes enough for the arcs: the count is checked at the end, as any other.
  CHECK(dimacs_reader_error_of("p sp 2000000 500000\nc " + std::string(4'000'000, 'x') + "\n") ==
        "1:1: the p line declares 500000 arcs, the file has 0");
  CHECK(dimacs_reader_error_of("p sp 999999999999 0\n") ==
        "1:6: too many nodes: 999999999999 (at most 100000000)");
}

TEST_CASE("dimacs_reader::a file large enough for two threads reads as it is written") {
  // About 6 MB of arc lines, with one other line somewhere: it must land in order, or stop the
  // second thread and still be read (or reported) exactly where it is.
  constexpr std::uint32_t kNodes = 5000, kArcs = 400'000;
  const std::vector<std::string> others{"c a comment", "",           "n 7 seven", "c decimals 2",
                                        "a 1 x 3",     "a 1 9999 3", "a 1 2"};
  std::mt19937_64 rng(20261215);
  // The arcs are drawn once (drawing and printing them is most of the test's time); each round
  // puts the other line before arc `at`.
  std::vector<Constraint> arcs;
  std::string lines;
  std::vector<std::size_t> line_at;  // by arc: where its line starts in `lines`
  for (std::uint32_t k = 0; k < kArcs; ++k) {
    const auto from = static_cast<TimepointId>(rng() % kNodes),
               to = static_cast<TimepointId>(rng() % kNodes);
    const auto weight = static_cast<Ticks>(rng() % 2'000'001) - 1'000'000;
    arcs.push_back(Constraint{from, to, std::nullopt, weight});
    line_at.push_back(lines.size());
    lines += "a " + std::to_string(from + 1) + " " + std::to_string(to + 1) + " " +
             integer_text(weight) + "\n";
  }
  line_at.push_back(lines.size());
  for (std::size_t round = 0; round < 2 * others.size(); ++round) {
    const auto& other = others[round % others.size()];
    // Near the middle (where the second thread starts), else anywhere.
    const auto at = round % 2 == 0 ? std::uniform_int_distribution<std::uint32_t>(
                                         kArcs / 2 - 3000, kArcs / 2 + 3000)(rng)
                                   : std::uniform_int_distribution<std::uint32_t>(0, kArcs)(rng);
    const std::string_view all(lines);
    const auto text = "p sp " + std::to_string(kNodes) + " " + std::to_string(kArcs) + "\n" +
                      std::string(all.substr(0, line_at[at])) + other + "\n" +
                      std::string(all.substr(line_at[at]));
    REQUIRE(text.size() > (std::size_t{5} << 20));
    CAPTURE(round);
    CAPTURE(at);
    const auto line = std::to_string(at + 2);
    if (other.starts_with("a ")) {
      const auto expected = other == "a 1 x 3" ? line + ":5: expected a node number, got \"x\""
                            : other == "a 1 9999 3"
                                ? line +
                                      ":5: node 9999 is out of range 1..5000 (the p line "
                                      "declares 5000 nodes)"
                                : line + ":6: expected weight, got end of line";
      CHECK(dimacs_reader_error_of(text) == expected);
      continue;
    }
    const auto network = test::read_dimacs_text(text).network;
    const auto same = [](const Constraint& a, const Constraint& b) {
      return a.from == b.from && a.to == b.to && a.lower == b.lower && a.upper == b.upper;
    };
    CHECK(std::equal(network.constraints.begin(), network.constraints.end(), arcs.begin(),
                     arcs.end(), same));
    CHECK(network.timepoints.name(6) == (other == "n 7 seven" ? "seven" : "7"));
    CHECK(network.decimals == (other == "c decimals 2" ? 2 : 0));
  }
}

TEST_CASE("dimacs_reader::arc lines in every spelling read as a whitespace split says") {
  // Plain lines take a fast path; any other spelling must read the same through the general
  // one. The oracle: split on blanks, three fields, each all digits (the weight may have a
  // minus), nodes in range, the weight in int64.
  const std::vector<std::string> numbers{"1",
                                         "2",
                                         "7",
                                         "007",
                                         "0",
                                         "8",
                                         "-3",
                                         "+4",
                                         "-0",
                                         "x",
                                         "1.5",
                                         "",
                                         "999999999999999999",
                                         "9223372036854775807",
                                         "-9223372036854775807",
                                         "99999999999999999999"};
  const std::vector<std::string> blanks{" ", "  ", "\t", " \t"};
  constexpr std::uint64_t kNodes = 7;
  const auto oracle = [&](const std::string& line) -> std::optional<Constraint> {
    std::vector<std::string> fields;
    std::string field;
    for (const char c : line + " ") {
      if (c == ' ' || c == '\t' || c == '\r') {
        if (!field.empty()) fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    const auto digits = [](const std::string& f, bool sign) {
      const auto body = sign && f.starts_with('-') ? f.substr(1) : f;
      return !body.empty() && body.size() <= 19 &&
             std::all_of(body.begin(), body.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (fields.size() != 4 || fields[0] != "a" || !digits(fields[1], false) ||
        !digits(fields[2], false) || !digits(fields[3], true))
      return std::nullopt;
    const auto from = std::stoull(fields[1]), to = std::stoull(fields[2]);
    if (from < 1 || from > kNodes || to < 1 || to > kNodes) return std::nullopt;
    const auto weight = std::stoll(fields[3]);
    return Constraint{static_cast<TimepointId>(from - 1), static_cast<TimepointId>(to - 1),
                      std::nullopt, weight};
  };
  std::mt19937_64 rng(20261219);
  int accepted = 0;
  for (int round = 0; round < 4000; ++round) {
    const auto pick = [&](const auto& v) { return v[rng() % v.size()]; };
    const auto blank = [&] { return rng() % 3 == 0 ? pick(blanks) : std::string(" "); };
    const auto number = [&] { return rng() % 2 == 0 ? std::to_string(rng() % 9) : pick(numbers); };
    auto line = "a" + blank() + number() + blank() + number() + blank() + number();
    if (rng() % 5 == 0) line += pick(std::vector<std::string>{"\r", " ", " 5", "\t\r"});
    if (line.find("99999999999999999999") != std::string::npos) continue;  // wider ticks
    CAPTURE(line);
    const auto expected = oracle(line);
    const auto text = "p sp " + std::to_string(kNodes) + " 1\n" + line + "\n";
    if (!expected) {
      CHECK(dimacs_reader_error_of(text) != "no error");
      continue;
    }
    ++accepted;
    const auto network = test::read_dimacs_text(text).network;
    REQUIRE(network.constraints.size() == 1);
    CHECK(network.constraints[0].from == expected->from);
    CHECK(network.constraints[0].to == expected->to);
    CHECK(network.constraints[0].upper == expected->upper);
  }
  CHECK(accepted > 800);
}
