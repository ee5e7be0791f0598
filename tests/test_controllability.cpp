#include <doctest/doctest.h>

#include "oracle.hpp"
#include "stn/model/distance_graph.hpp"
#include "stn/stnu/controllability.hpp"
#include "stnu_oracle.hpp"

namespace stn {
inline namespace STN_TICKS {

namespace {

DynamicControllability dynamic(const Network& network, DcAlgorithm algorithm = DcAlgorithm::rul) {
  return check_dynamic_controllability(network, distance_graph(network), algorithm);
}

constexpr DcAlgorithm kAlgorithms[] = {DcAlgorithm::rul, DcAlgorithm::morris2014};

/// `rows` as make_network's, with the links' rows first: the first `links` rows are contingent.
Network stnu(const std::vector<std::vector<std::string>>& rows, std::size_t links) {
  auto network = test::make_network(rows);
  network.annotations.resize(network.constraints.size());
  for (std::size_t i = 0; i < links; ++i) network.annotations[i].contingent = true;
  return network;
}

/// Both checkers against the closure of the rules on `network`, each certificate checked;
/// returns the closure's answer.
bool against_closure(const Network& network) {
  const bool closure = test::dc_by_closure(network);
  for (const auto algorithm : kAlgorithms) {
    CAPTURE(static_cast<int>(algorithm));
    const auto checked = dynamic(network, algorithm);
    CHECK(checked.controllable() == closure);
    if (checked.cycle) CHECK_FALSE(semi_reducible_problem(network, *checked.cycle));
  }
  return closure;
}

}  // namespace

TEST_CASE("controllability::check_dynamic_controllability against the closure of the rules") {
  std::mt19937_64 rng(17);
  int controllable = 0, uncontrollable = 0, inconsistent = 0;
  for (int round = 0; round < 3000; ++round) {
    const auto network = test::random_stnu(rng, round % 3 == 0 ? 9 : 6);
    CAPTURE(round);
    against_closure(network);
    const auto answer = dynamic(network);
    if (answer.inconsistent) {
      ++inconsistent;
      CHECK(test::floyd_warshall(network).negative_cycle);
    } else {
      CHECK_FALSE(test::floyd_warshall(network).negative_cycle);  // DC implies consistent
    }
    uncontrollable += answer.cycle ? 1 : 0;
    controllable += answer.controllable() ? 1 : 0;
  }
  CHECK(controllable > 300);
  CHECK(uncontrollable > 300);
  CHECK(inconsistent > 30);
}

TEST_CASE("controllability::check_dynamic_controllability at the label-removal boundary") {
  // D(X) = y - x exactly, where the label goes: a checker that keeps it there (or drops it a
  // tick early) answers wrong on some of these.
  std::mt19937_64 rng(29);
  int controllable = 0, uncontrollable = 0;
  for (int round = 0; round < 3000; ++round) {
    const auto network = test::random_boundary_stnu(rng, round % 3 == 0 ? 8 : 6);
    CAPTURE(round);
    const bool closure = against_closure(network);
    controllable += closure ? 1 : 0;
    uncontrollable += closure ? 0 : 1;
  }
  CHECK(controllable > 300);
  CHECK(uncontrollable > 300);
}

TEST_CASE("controllability::check_dynamic_controllability against the game, played out") {
  std::mt19937_64 rng(31);
  int controllable = 0, uncontrollable = 0;
  for (int round = 0; round < test::scaled(1500); ++round) {
    const auto network = test::random_tiny_stnu(rng);
    CAPTURE(round);
    Ticks span = 0;  // room enough for any strategy: the bounds' magnitudes, summed
    const auto magnitude = [](std::optional<Ticks> b) { return b ? std::max(*b, -*b) : Ticks{0}; };
    for (const auto& c : network.constraints) span += magnitude(c.lower) + magnitude(c.upper);
    const bool game = test::dc_by_game(network, static_cast<int>(span));
    for (const auto algorithm : kAlgorithms)
      CHECK(dynamic(network, algorithm).controllable() == game);
    (game ? controllable : uncontrollable) += 1;
  }
  CHECK(controllable > test::scaled(150));
  CHECK(uncontrollable > test::scaled(150));
}

TEST_CASE("controllability::check_strong_controllability against the vertices of the box") {
  std::mt19937_64 rng(23);
  int strong = 0, weak = 0;
  for (int round = 0; round < test::scaled(3000); ++round) {
    const auto network = test::random_stnu(rng, 7);
    CAPTURE(round);
    const auto answer = check_strong_controllability(network);
    CHECK(answer.controllable() == test::sc_by_vertices(network));
    if (answer.controllable()) {
      ++strong;
      CHECK(test::schedule_works_for_every_outcome(network, answer.schedule));
      CHECK(dynamic(network).controllable());  // strong implies dynamic
    } else {
      ++weak;
      Ticks sum = 0;
      for (const auto& arc : answer.cycle->arcs) sum += arc.weight;
      CHECK(sum == answer.cycle->sum);
      CHECK(sum < 0);
    }
  }
  CHECK(strong > test::scaled(300));
  CHECK(weak > test::scaled(300));
}

TEST_CASE("controllability::worked examples") {
  SUBCASE("a deadline tighter than the link's upper bound is not DC, a looser one is") {
    // Z -> A [0, 0], drive A -> C [20, 40]; arrive by 30 (not DC) or by 45 (DC).
    const auto tight =
        stnu({{"A", "C", "20", "40"}, {"Z", "A", "0", "0"}, {"Z", "C", "-", "30"}}, 1);
    const auto loose =
        stnu({{"A", "C", "20", "40"}, {"Z", "A", "0", "0"}, {"Z", "C", "-", "45"}}, 1);
    const auto answer = dynamic(tight);
    REQUIRE(answer.cycle);
    CHECK(answer.cycle->sum == -10);
    CHECK(dynamic(loose).controllable());
    CHECK_FALSE(check_strong_controllability(tight).controllable());
    CHECK(check_strong_controllability(loose).controllable());
  }
  SUBCASE("a timepoint that must come 1 to 2 before the link's end is not DC") {
    const auto network = stnu({{"A", "C", "1", "10"}, {"X", "C", "1", "2"}}, 1);
    const auto answer = dynamic(network);
    REQUIRE(answer.cycle);
    CHECK(answer.cycle->steps.size() == 4);
    CHECK(answer.cycle->sum == -8);
  }
  SUBCASE("a wait rescues it: DC, not strongly controllable") {
    // X at least 6 after A, within [-2, 1] of C: wait for C (or A + 6), then execute X.
    const auto network =
        stnu({{"A", "C", "5", "10"}, {"A", "X", "6", "-"}, {"C", "X", "-2", "1"}}, 1);
    CHECK(dynamic(network).controllable());
    CHECK_FALSE(check_strong_controllability(network).controllable());
    CHECK(test::dc_by_closure(network));
  }
  SUBCASE("a duration longer than the room it has after a handover is not DC") {
    // B starts 0..1 after A ends; both durations [1, 5]; their ends within 2 of each other.
    const auto network = stnu({{"A", "CA", "1", "5"},
                               {"B", "CB", "1", "5"},
                               {"CA", "B", "0", "1"},
                               {"CA", "CB", "-", "2"}},
                              2);
    CHECK(dynamic(network).controllable() == test::dc_by_closure(network));
    CHECK_FALSE(dynamic(network).controllable());
  }
  SUBCASE("links that activate one another: not DC, not strongly controllable") {
    const auto network = stnu({{"A", "C", "0", "5"}, {"C", "A", "0", "5"}}, 2);
    const auto dc = dynamic(network);
    REQUIRE(dc.cycle);
    CHECK(dc.cycle->sum == -10);
    const auto sc = check_strong_controllability(network);
    REQUIRE(sc.link_cycle);
    CHECK(sc.link_cycle->sum == -10);
    CHECK_FALSE(semi_reducible_problem(network, *sc.link_cycle));
  }
  SUBCASE("a search that waits for two links, one of which needs it back: not DC") {
    // C's search reaches A1 and A2 (links not yet bypassed) and waits for both. Whichever of
    // theirs runs first reaches A, whose link is in progress: the cycle A -> C1 -UC-> A1 -> C
    // -UC-> A (or through A2 and C2), 5 - 10 + 5 - 10. The other link, queued on the stack
    // between the two, is no part of it.
    const auto network = stnu({{"A", "C", "1", "10"},
                               {"A1", "C1", "1", "10"},
                               {"A2", "C2", "1", "10"},
                               {"A", "C1", "-", "5"},
                               {"A", "C2", "-", "5"},
                               {"A1", "C", "-", "5"},
                               {"A2", "C", "-", "5"}},
                              3);
    CHECK_FALSE(against_closure(network));
    const auto answer = dynamic(network);
    REQUIRE(answer.cycle);
    CHECK(answer.cycle->sum == -10);
    CHECK(answer.cycle->steps.size() == 4);
  }
  SUBCASE("a queued link that comes up again in the chain is closed once") {
    // C waits for A1 (reached first) and A2; C1's search waits for A2 in turn, so A2's link
    // stands twice on the stack; C2's reaches A: A -> C2 -UC-> A2 -> C1 -UC-> A1 -> C -UC-> A.
    const auto network = stnu({{"A", "C", "1", "10"},
                               {"A1", "C1", "1", "10"},
                               {"A2", "C2", "1", "10"},
                               {"A1", "C", "-", "3"},
                               {"A2", "C", "-", "5"},
                               {"A2", "C1", "-", "5"},
                               {"A", "C2", "-", "5"}},
                              3);
    CHECK_FALSE(against_closure(network));
    const auto answer = dynamic(network);
    REQUIRE(answer.cycle);
    CHECK(answer.cycle->sum == -17);
    CHECK(answer.cycle->steps.size() == 6);
  }
  SUBCASE("an inconsistent network is reported as inconsistent") {
    const auto network = stnu({{"A", "C", "1", "10"}, {"A", "C", "11", "12"}}, 1);
    CHECK(dynamic(network).inconsistent);
  }
}

TEST_CASE("controllability::semi_reducible_problem rejects what is not a certificate") {
  const auto network = test::make_network({{"A", "C", "1", "10"}, {"X", "C", "1", "2"}});
  auto stnu_network = network;
  stnu_network.annotations.resize(2);
  stnu_network.annotations[0].contingent = true;
  const auto answer = dynamic(stnu_network);
  REQUIRE(answer.cycle);
  const auto& good = *answer.cycle;
  CHECK_FALSE(semi_reducible_problem(stnu_network, good));
  SUBCASE("a weight not the input's") {
    auto bad = good;
    bad.steps[1].weight -= 1;
    bad.sum -= 1;
    CHECK(semi_reducible_problem(stnu_network, bad) == "step 2: its weight is not the input's");
  }
  SUBCASE("steps that do not join up") {
    auto bad = good;
    bad.steps.erase(bad.steps.begin() + 1);
    CHECK(semi_reducible_problem(stnu_network, bad).has_value());
  }
  SUBCASE("a lower case without a moat") {
    // A -> C lower case 1, C -> A upper case -10: its own upper case right after it.
    SemiReducibleCycle bad{
        {{0, 1, 1, StepKind::lower_case, 0, false}, {1, 0, -10, StepKind::upper_case, 0, false}},
        -9};
    CHECK(semi_reducible_problem(stnu_network, bad) ==
          "step 1: its moat ends in the upper case of its own link, which cannot reduce it");
  }
  SUBCASE("a link read as a bound") {
    CHECK(semi_reducible_problem(network, good) == "step 1: a bound is used as a link");
  }
}

}  // namespace STN_TICKS
}  // namespace stn
