#include <doctest/doctest.h>

#include <random>

#include "oracle.hpp"
#include "stn/io/json_tree.hpp"
#include "stn/report/session.hpp"

using namespace stn;

namespace {

Session open(Network network) {
  auto opened = open_session(std::move(network), true);
  REQUIRE(opened.session.has_value());
  return std::move(*opened.session);
}

/// An answer: one line of JSON.
JsonNode answer_json(const std::string& answer) {
  INFO(answer);
  REQUIRE(answer.find('\n') == std::string::npos);
  return test::json_of(answer);
}

bool ok(const std::string& answer) {
  return answer_json(answer).member("ok")->text == "true";
}

/// The state a request may change, as the session itself dumps it.
std::string dumped(Session& session) {
  return session.answer(R"({"op": "dump"})", 0);
}

}  // namespace

TEST_CASE("session: each op answers as the protocol says") {
  auto network = test::make_network({{"O", "A", "0", "10"}});
  network.origin = 0;
  auto session = open(std::move(network));
  std::uint64_t line = 0;
  auto ask = [&](std::string_view request) { return session.answer(request, ++line); };
  CHECK(ask(R"({"op": "hello"})") ==
        R"({"ok": true, "protocol": 1, "timepoints": 2, "constraints": 1})");
  CHECK(ask(R"({"op": "add", "id": "ab", "from": "A", "to": "B", "bounds": [2, 5]})") ==
        R"({"ok": true, "consistent": true})");
  CHECK(ask(R"({"op": "bound", "from": "O", "to": "B"})") == R"({"ok": true, "bounds": [2, 15]})");
  CHECK(ask(R"({"op": "bound", "from": "B", "to": "O"})") ==
        R"({"ok": true, "bounds": [-15, -2]})");
  // B -> A within [-1, 1] contradicts A -> B in [2, 5]: refused, with both in the cycle.
  const auto refused =
      ask(R"({"op": "add", "id": "ba", "from": "B", "to": "A", "bounds": [-1, 1]})");
  CHECK(refused ==
        R"({"ok": true, "consistent": false, "sum": -1, "conflict": [{"from": "A", "to": "B", )"
        R"("weight": 1, "constraint": 2, "id": "ba", "bound": "lower"}, {"from": "B", "to": "A", )"
        R"("weight": -2, "constraint": 1, "id": "ab", "bound": "lower"}]})");
  CHECK(ask(R"({"op": "bound", "from": "A", "to": "B", "tag": 7})") ==
        R"({"ok": true, "bounds": [2, 5], "tag": 7})");
  CHECK(ask(R"({"op": "push"})") == R"({"ok": true, "depth": 1})");
  CHECK(ask(R"({"op": "tighten", "id": "ab", "bounds": [3, 4]})") ==
        R"({"ok": true, "consistent": true})");
  CHECK(ask(R"({"op": "add", "from": "B", "to": "C", "bounds": [0.5, null]})") ==
        R"({"ok": true, "consistent": true})");
  CHECK(ask(R"({"op": "window", "timepoint": "C"})") == R"({"ok": true, "window": [3.5, null]})");
  CHECK(ask(R"({"op": "pop"})") == R"({"ok": true, "depth": 0})");
  CHECK(ask(R"({"op": "bound", "from": "A", "to": "B"})") == R"({"ok": true, "bounds": [2, 5]})");
  CHECK(ask(R"({"op": "window", "timepoint": "C"})")
            .starts_with(R"({"ok": false, "error": "no timepoint is called \"C\"")"));
  CHECK(ask(R"({"op": "remove", "id": "ab"})") == R"({"ok": true})");
  CHECK(ask(R"({"op": "window", "timepoint": "B"})") == R"({"ok": true, "window": [0, null]})");
  CHECK(
      ask(R"({"op": "stats"})")
          .starts_with(R"({"ok": true, "timepoints": 3, "constraints": 1, "arcs": 2, "depth": 0)"));
  CHECK(ask(R"({"op": "schedule", "tag": "s"})").ends_with(R"(, "tag": "s"})"));
  CHECK(ok(ask(R"({"op": "check"})")));
  CHECK(ok(ask(R"({"op": "explain", "from": "O", "to": "A"})")));
  CHECK(ok(ask(R"({"op": "dump", "format": "dimacs"})")));
}

TEST_CASE("session: a bad request is answered with its line and changes nothing") {
  auto session = open(test::make_network({{"A", "B", "0", "10"}, {"B", "C", "1", "4"}}));
  const auto before = dumped(session);
  const std::pair<const char*, const char*> bad[] = {
      {"{\"op\": \"add\"", "syntax error"},
      {"[1, 2]", "a request is a JSON object, not an array"},
      {R"({"op": "ad"})", "unknown op \"ad\""},
      {R"({"op": "bund"})", "unknown op \"bund\" (did you mean bound?)"},
      {R"({"op": 3})", "\"op\" must be a string, not a number"},
      {R"({"from": "A"})", "the request has no \"op\""},
      {R"({"op": "add", "from": "A", "to": "B"})", "the request has no \"bounds\""},
      {R"({"op": "add", "from": "A", "to": "B", "bounds": [1]})",
       "\"bounds\" must be [lower, upper]"},
      {R"({"op": "add", "from": "A", "to": "B", "bounds": ["1", 2]})",
       "a bound must be a number or null, not a string"},
      {R"({"op": "add", "from": "A", "to": "Z", "bounds": [1, 2], "contingnt": true})",
       "unknown member \"contingnt\" (did you mean contingent?)"},
      {R"({"op": "add", "from": "A", "to": "Z", "bounds": [-1, 2], "contingent": true})",
       "contingent"},
      {R"({"op": "remove", "id": "nobody"})", "no constraint has id \"nobody\""},
      {R"({"op": "remove", "constraint": 7})", "no constraint is number 7"},
      {R"({"op": "tighten", "constraint": 0, "id": "x", "bounds": [0, 1]})", "not both"},
      {R"({"op": "bound", "from": "A", "to": "D"})", "no timepoint is called \"D\""},
      {R"({"op": "pop"})", "pop without a push to return to"},
      {R"({"op": "dump", "format": "jsn"})", "unknown format \"jsn\" (did you mean json?)"},
      {R"({"op": "hello", "tag": [1]})", "\"tag\" must be"},
      {R"({"op": "add", "from": "", "to": "B", "bounds": [0, 1]})", "cannot be empty"},
      {R"({"op": "bound", "from": "A", "to": "B", "from": "C"})", "member \"from\" is given twice"},
      {R"({"op": "push", "op": "pop"})", "member \"op\" is given twice"},
  };
  std::uint64_t line = 10;
  for (const auto& entry : bad) {
    const auto* words = entry.second;
    INFO(std::string(entry.first));
    const auto answer = session.answer(entry.first, ++line);
    INFO(answer);
    const auto root = answer_json(answer);
    CHECK(root.member("ok")->text == "false");
    CHECK(root.member("error")->text.find(words) != std::string::npos);
    CHECK(root.member("line")->text == std::to_string(line));
    CHECK(dumped(session) == before);
  }
  // Every later request is answered as if the bad ones had not been there.
  CHECK(session.answer(R"({"op": "bound", "from": "A", "to": "C"})", 99) ==
        R"({"ok": true, "bounds": [1, 14]})");
}

TEST_CASE("session: an inconsistent network starts no session") {
  const auto opened =
      open_session(test::make_network({{"A", "B", "5", "9"}, {"B", "A", "-3", "-1"}}), true);
  CHECK(!opened.session.has_value());
  CHECK(opened.refusal.status == 1);
  CHECK(opened.refusal.report.starts_with(R"({"consistent": false, "negative_cycle")"));
}

TEST_CASE("session: random requests, garbage among them, answer as the oracle on the network") {
  std::mt19937_64 rng(360);
  int conflicts = 0, errors = 0, bounds = 0;
  for (int round = 0; round < 150; ++round) {
    auto network = test::random_network(rng, test::consistent_options(round, 5, 4, 6));
    auto session = open(network);
    std::vector<std::string> ids;
    for (int step = 0; step < 40; ++step) {
      const auto n = session.network().network().timepoints.size();
      auto name = [&] {
        return rng() % 6 == 0 || n == 0 ? "t" + std::to_string(rng() % 9)
                                        : session.network().network().timepoints.name(rng() % n);
      };
      auto number = [&] {
        const auto whole = std::to_string(static_cast<int>(rng() % 31) - 10);
        return rng() % 4 == 0 ? whole + ".5" : whole;
      };
      std::string request;
      switch (rng() % 6) {
        case 0:
        case 1: {
          const auto id = "k" + std::to_string(step);
          request = R"({"op": "add", "id": ")" + id + R"(", "from": ")" + name() + R"(", "to": ")" +
                    name() + R"(", "bounds": [)" + number() + ", " + number() + "]}";
          ids.push_back(id);
          break;
        }
        case 2:
          request = ids.empty() ? R"({"op": "push"})"
                                : R"({"op": "remove", "id": ")" + ids[rng() % ids.size()] + "\"}";
          break;
        case 3:
          request = rng() % 2 == 0 ? R"({"op": "push"})" : R"({"op": "pop"})";
          break;
        default:
          request = R"({"op": "bound", "from": ")" + name() + R"(", "to": ")" + name() + "\"}";
          break;
      }
      // One request in five damaged: cut short, or a byte changed.
      if (rng() % 5 == 0) {
        if (rng() % 2 == 0) {
          request.resize(rng() % request.size());
        } else {
          request[rng() % request.size()] = static_cast<char>(rng() % 128);
        }
      }
      const auto before = dumped(session);
      const auto answer = session.answer(request, static_cast<std::uint64_t>(step) + 1);
      const auto root = answer_json(answer);
      if (root.member("ok")->text == "false") {
        ++errors;
        CHECK(dumped(session) == before);
        continue;
      }
      if (const auto* consistent = root.member("consistent");
          consistent && consistent->text == "false") {
        ++conflicts;
        CHECK(dumped(session) == before);
      }
      const auto snapshot = session.network().snapshot();
      const auto oracle = test::floyd_warshall(snapshot);
      REQUIRE(!oracle.negative_cycle);
      if (const auto* pair = root.member("bounds")) {
        ++bounds;
        const auto asked = test::json_of(request);
        const auto* from = asked.member("from");
        const auto* to = asked.member("to");
        const auto a = *snapshot.timepoints.find(from->text),
                   b = *snapshot.timepoints.find(to->text);
        const auto& upper = oracle.d[a][b];
        const auto& back = oracle.d[b][a];
        CHECK(pair->children[1].text ==
              (upper ? snapshot.decimal_text(static_cast<Ticks>(*upper)) : "null"));
        CHECK(pair->children[0].text ==
              (back ? snapshot.decimal_text(static_cast<Ticks>(-*back)) : "null"));
      }
    }
  }
  CHECK(conflicts > 100);
  CHECK(errors > 300);
  CHECK(bounds > 500);
}

TEST_CASE("session: an answer quoting a garbled request is valid UTF-8") {
  auto session = open(test::make_network({{"A", "B", "0", "10"}}));
  for (const std::string garbled :
       {"\xff\xfe{", "{\"op\": \xc0\xaf}", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    const auto answer = session.answer(garbled, 1);
    INFO(answer);
    CHECK(answer_json(answer).member("ok")->text == "false");  // nlohmann checks UTF-8 strictly
    CHECK(answer.find('\xff') == std::string::npos);
  }
}
