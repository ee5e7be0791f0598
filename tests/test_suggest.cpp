#include <doctest/doctest.h>

#include "stn/base/suggest.hpp"

using namespace stn;

TEST_CASE("suggest::nearest") {
  const std::vector<std::string> options{"--format", "--from", "--output", "--quiet"};
  CHECK(nearest("--fromat", options) == "--format");  // a swap of neighbours is one edit
  CHECK(nearest("--outptu", options) == "--output");
  CHECK(nearest("--frm", options) == "--from");
  CHECK_FALSE(nearest("--verbose", options).has_value());  // too far from all of them
  CHECK_FALSE(nearest("--format", options).has_value());   // the word itself is no suggestion
  const std::vector<std::string> commands{"check", "apsp", "minimize", "schedule", "dispatch"};
  CHECK(nearest("chek", commands) == "check");
  CHECK(nearest("shedule", commands) == "schedule");
  CHECK_FALSE(nearest("ab", commands).has_value());  // short words need exact matches
  CHECK(did_you_mean("orign", {"origin", "name"}) == " (did you mean origin?)");
  CHECK(did_you_mean("zzz", {"origin"}).empty());
  // Another case of the same name, however short, before any nearer spelling.
  CHECK(nearest("a", {"B", "A"}) == "A");
  CHECK(nearest("start", {"stat", "Start"}) == "Start");
  CHECK_FALSE(nearest("a", {"b", "ab"}).has_value());
}
