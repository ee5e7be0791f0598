#include <doctest/doctest.h>

#include <random>

#include "oracle.hpp"
#include "stn/algorithms/incremental.hpp"
#include "stn/algorithms/schedule.hpp"

using namespace stn;

namespace stn {
inline namespace STN_TICKS {
struct IncrementalNetworkProbe {
  static void set_epoch(IncrementalNetwork& engine, std::uint32_t epoch) { engine.epoch_ = epoch; }
  /// The three solutions the engine keeps, each as times of the distance graph: its
  /// potential, the earliest one (minus the reversed graph's potential), and the searches'.
  static std::vector<std::vector<Ticks>> solutions(const IncrementalNetwork& engine) {
    std::vector<Ticks> earliest;
    for (const auto q : engine.reverse_) earliest.push_back(-q);
    return {engine.potential_, earliest, engine.middle_};
  }
};
}  // namespace STN_TICKS
}  // namespace stn

namespace {

IncrementalNetwork start(const Network& network) {
  const auto graph = distance_graph(network);
  auto result = check_network(network, graph);
  REQUIRE(result.consistent());
  return IncrementalNetwork(network, std::move(result.potential));
}

/// The live network as text, to compare states: names, and constraints with ids in slot order.
std::string state_of(const IncrementalNetwork& engine) {
  const auto& net = engine.network();
  std::string text;
  for (TimepointId v = 0; v < net.timepoints.size(); ++v) text += net.timepoints.name(v) + ",";
  text += "|";
  for (std::uint32_t slot = 0; slot < net.constraints.size(); ++slot) {
    if (!engine.alive(slot)) continue;
    const auto& c = net.constraints[slot];
    text += std::to_string(slot) + ":" + std::to_string(c.from) + ">" + std::to_string(c.to) + "[" +
            (c.lower ? integer_text(*c.lower) : "-") + "," +
            (c.upper ? integer_text(*c.upper) : "-") + "]" + net.annotations[slot].id + ";";
  }
  return text;
}

/// A conflict is a real negative cycle: closed, each arc the bound of a constraint present
/// (`fresh`: the slot of the constraint being added or rebounded, whose bounds it holds now),
/// and weighing `sum` < 0.
void check_conflict(const IncrementalNetwork& engine, const NegativeCycle& cycle,
                    std::uint32_t fresh) {
  const auto& net = engine.network();
  REQUIRE(!cycle.arcs.empty());
  CHECK(cycle.arcs.front().source.constraint() == fresh);
  Ticks sum = 0;
  for (std::size_t i = 0; i < cycle.arcs.size(); ++i) {
    const auto& arc = cycle.arcs[i];
    CHECK(arc.to == cycle.arcs[(i + 1) % cycle.arcs.size()].from);
    const auto slot = arc.source.constraint();
    CHECK((slot == fresh || engine.alive(slot)));
    const auto& c = net.constraints[slot];
    CHECK(arc.from == (arc.source.is_lower() ? c.to : c.from));
    if (slot != fresh) CHECK(arc.weight == test::weight_of(net, arc.source));
    sum += arc.weight;
  }
  CHECK(sum == cycle.sum);
  CHECK(sum < 0);
}

/// After every change: the potential and the two other solutions kept satisfy every live
/// constraint, and the distances between `pairs` random pairs are Floyd-Warshall's on the live
/// network.
void check_answers(IncrementalNetwork& engine, std::mt19937_64& rng, int pairs) {
  const auto snapshot = engine.snapshot();
  CHECK(satisfies(snapshot, engine.potential()));
  for (const auto& solution : IncrementalNetworkProbe::solutions(engine))
    CHECK(satisfies(snapshot, solution));
  CHECK(engine.arc_count() == distance_graph(snapshot).arcs.size());
  const auto oracle = test::floyd_warshall(snapshot);
  REQUIRE(!oracle.negative_cycle);
  const auto n = static_cast<TimepointId>(snapshot.timepoints.size());
  if (n == 0) return;
  for (int k = 0; k < pairs; ++k) {
    const auto a = static_cast<TimepointId>(rng() % n), b = static_cast<TimepointId>(rng() % n);
    const auto d = engine.distance(a, b);
    std::string potentials;
    for (const auto p : engine.potential()) potentials += integer_text(p) + " ";
    INFO(state_of(engine), " potentials ", potentials, " from ", a, " to ", b, " engine ",
         d ? integer_text(*d) : "none", " oracle ",
         oracle.d[a][b] ? integer_text(static_cast<Ticks>(*oracle.d[a][b])) : "none");
    REQUIRE(d.has_value() == oracle.d[a][b].has_value());
    if (d) CHECK(test::Wide{*d} == *oracle.d[a][b]);
  }
}

Annotation annotated(std::string id) {
  Annotation annotation;
  annotation.id = std::move(id);
  return annotation;
}

Bound random_bound(std::mt19937_64& rng, Ticks around, Ticks spread) {
  if (rng() % 6 == 0) return std::nullopt;
  return around + static_cast<Ticks>(rng() % (2 * spread + 1)) - spread;
}

}  // namespace

TEST_CASE("incremental: every change answers as Floyd-Warshall on the network it leaves") {
  std::mt19937_64 rng(36);
  int conflicts = 0, adds = 0, pops = 0;
  for (int round = 0; round < test::scaled(400); ++round) {
    const int size = 1 + static_cast<int>(rng() % (round % 10 == 0 ? 25 : 8));
    auto network = test::random_network(rng, test::consistent_options(round, 5, 1000, size));
    network.decimals = 0;
    auto engine = start(network);
    // The states at each push, to compare after the matching pop.
    std::vector<std::string> pushed;
    for (int step = 0; step < 60; ++step) {
      const auto n = engine.network().timepoints.size();
      const auto choice = rng() % 10;
      if (choice < 5 || engine.constraint_count() == 0) {
        // Between known timepoints mostly, sometimes a new one; bounds near the distance the
        // network implies, so that many adds conflict and many are tight.
        auto name = [&] {
          return n > 0 && rng() % 5 != 0 ? engine.network().timepoints.name(rng() % n)
                                         : "new" + std::to_string(rng() % 1000);
        };
        const auto from_name = name(), to_name = name();
        const auto before = state_of(engine);
        // The timepoints are made first (as the session does, under a mark of its own).
        engine.push();
        const auto from = engine.timepoint(from_name), to = engine.timepoint(to_name);
        const auto implied = engine.distance(from, to).value_or(static_cast<Ticks>(rng() % 20));
        auto lower = random_bound(rng, implied - 3, 6);
        auto upper = random_bound(rng, implied + 1, 6);
        const auto slot_before = engine.network().constraints.size();
        Network with = engine.snapshot();
        with.add(Constraint{from, to, lower, upper});
        const bool expect_conflict = test::floyd_warshall(with).negative_cycle;
        ++adds;
        const auto conflict =
            engine.add(Constraint{from, to, lower, upper}, annotated("c" + std::to_string(step)));
        CHECK(conflict.has_value() == expect_conflict);
        if (conflict) {
          ++conflicts;
          // The slot it was given still holds it, for the report.
          std::uint32_t fresh = conflict->arcs.front().source.constraint();
          CHECK(!engine.alive(fresh));
          CHECK(engine.network().constraints[fresh].from == from);
          CHECK(fresh <= slot_before);
          check_conflict(engine, *conflict, fresh);
          engine.pop();
          CHECK(state_of(engine) == before);
        } else {
          engine.merge();
        }
        if (engine.depth() == 0) CHECK(engine.trail_size() == 0);
      } else if (choice < 7) {
        std::vector<std::uint32_t> live;
        for (std::uint32_t s = 0; s < engine.network().constraints.size(); ++s)
          if (engine.alive(s)) live.push_back(s);
        const auto slot = live[rng() % live.size()];
        if (choice == 5) {
          engine.remove(slot);
        } else {
          const auto& c = engine.network().constraints[slot];
          const auto implied = engine.distance(c.from, c.to).value_or(5);
          const auto before = state_of(engine);
          const auto lower = random_bound(rng, implied - 2, 5);
          const auto upper = random_bound(rng, implied, 5);
          Network with = engine.snapshot();
          // The snapshot numbers live slots in order: find this one's index.
          std::size_t index = 0;
          for (std::uint32_t s = 0; s < slot; ++s) index += engine.alive(s) ? 1 : 0;
          with.constraints[index].lower = lower;
          with.constraints[index].upper = upper;
          const bool expect_conflict = test::floyd_warshall(with).negative_cycle;
          const auto conflict = engine.set_bounds(slot, lower, upper);
          CHECK(conflict.has_value() == expect_conflict);
          if (conflict) {
            ++conflicts;
            check_conflict(engine, *conflict, slot);  // with the new bounds, then undone
            CHECK(state_of(engine) == before);
          }
        }
      } else if (choice < 9 || engine.depth() == 0) {
        pushed.push_back(state_of(engine));
        engine.push();
      } else {
        REQUIRE(engine.pop());
        ++pops;
        CHECK(state_of(engine) == pushed.back());
        pushed.pop_back();
      }
      check_answers(engine, rng, 6);
    }
    while (engine.pop()) {
      CHECK(state_of(engine) == pushed.back());
      pushed.pop_back();
    }
    CHECK(engine.trail_size() == 0);  // nothing left to undo: the trail is dropped
  }
  // The sequences must exercise both outcomes and the undo.
  CHECK(conflicts > adds / 10);
  CHECK(conflicts < adds * 9 / 10);
  CHECK(pops > test::scaled(1000));
}

TEST_CASE("incremental: raising the decimals keeps every answer, scaled") {
  auto network = test::make_network({{"A", "B", "2", "50"}, {"B", "C", "1", "-"}});
  auto engine = start(network);
  engine.push();
  REQUIRE(!engine.add(Constraint{0, 2, std::nullopt, Ticks{9}}, {}).has_value());
  REQUIRE(!engine.raise_decimals(2).has_value());
  CHECK(engine.network().decimals == 2);
  CHECK(engine.distance(0, 1) == Ticks{800});  // B before C, C within 9 of A
  CHECK(engine.distance(0, 2) == Ticks{900});
  CHECK(engine.distance(2, 0) == Ticks{-300});
  CHECK(satisfies(engine.snapshot(), engine.potential()));
  REQUIRE(engine.pop());
  CHECK(!engine.distance(0, 2).has_value());
  CHECK(engine.distance(0, 1) == Ticks{5000});
  CHECK(satisfies(engine.snapshot(), engine.potential()));
#ifndef STN_WIDE_TICKS
  // 50 * 10^18 ticks leave int64: nothing changes.
  CHECK(engine.raise_decimals(18).has_value());
  CHECK(engine.network().decimals == 2);
  CHECK(engine.distance(0, 1) == Ticks{5000});
#endif
}

TEST_CASE("incremental: a constraint that conflicts with itself, and one on a single timepoint") {
  auto engine = start(test::make_network({{"A", "B", "0", "10"}}));
  const auto inverted = engine.add(Constraint{0, 1, Ticks{5}, Ticks{3}}, {});
  REQUIRE(inverted.has_value());
  CHECK(inverted->arcs.size() == 2);
  CHECK(inverted->sum == -2);
  const auto loop = engine.add(Constraint{1, 1, Ticks{1}, Ticks{4}}, {});
  REQUIRE(loop.has_value());
  CHECK(loop->arcs.size() == 1);
  CHECK(!engine.add(Constraint{1, 1, Ticks{0}, Ticks{4}}, {}).has_value());
  CHECK(engine.constraint_count() == 2);
}

TEST_CASE("incremental: a bound of the largest tick is a bound, not none") {
  // P -> Q at most kTicksMax, no lower bound: with both times 0 the path's reduced length is
  // the largest tick itself, which the searches also start from as "no path yet".
  auto engine = start(Network{});
  const auto p = engine.timepoint("P"), q = engine.timepoint("Q");
  REQUIRE(!engine.add(Constraint{p, q, std::nullopt, kTicksMax}, {}).has_value());
  CHECK(engine.distance(p, q) == kTicksMax);
  CHECK(!engine.distance(q, p).has_value());
  REQUIRE(!engine.add(Constraint{q, p, std::nullopt, kTicksMax}, {}).has_value());
  CHECK(engine.distance(q, p) == kTicksMax);
  // Two arcs, the first of the largest tick: the searches have not met when it is looked at.
  auto chain = start(Network{});
  const auto a = chain.timepoint("A"), b = chain.timepoint("B"), c = chain.timepoint("C");
  REQUIRE(!chain.add(Constraint{a, b, std::nullopt, kTicksMax}, {}).has_value());
  REQUIRE(!chain.add(Constraint{b, c, std::nullopt, Ticks{0}}, {}).has_value());
  CHECK(chain.distance(a, c) == kTicksMax);
}

TEST_CASE("incremental: the searches' stamps wrap after 2^32 searches without a stale record") {
  // A -> B -> C -> D, [1, 2] each: D is 3 to 6 after A. One search stamps some records; the
  // stamp then wraps, and the records left at 0 (never touched) or at 1 (that search's) must
  // not pass for this search's.
  auto engine =
      start(test::make_network({{"A", "B", "1", "2"}, {"B", "C", "1", "2"}, {"C", "D", "1", "2"}}));
  CHECK(engine.distance(1, 2) == Ticks{2});
  IncrementalNetworkProbe::set_epoch(engine, UINT32_MAX);
  for (int round = 0; round < 4; ++round) {
    CHECK(engine.distance(0, 3) == Ticks{6});
    CHECK(engine.distance(3, 0) == Ticks{-3});
    CHECK(engine.distance(2, 1) == Ticks{-1});
  }
}

TEST_CASE("incremental: a new timepoint goes again with the pop that undoes it") {
  auto engine = start(test::make_network({{"A", "B", "0", "10"}}));
  engine.push();
  const auto c = engine.timepoint("C");
  const auto d = engine.timepoint("D");
  CHECK(engine.timepoint("C") == c);
  REQUIRE(!engine.add(Constraint{c, d, Ticks{1}, Ticks{2}}, annotated("cd")).has_value());
  CHECK(engine.find("cd").has_value());
  REQUIRE(engine.pop());
  CHECK(engine.network().timepoints.size() == 2);
  CHECK(!engine.network().timepoints.find("C").has_value());
  CHECK(!engine.network().timepoints.find("D").has_value());
  CHECK(!engine.find("cd").has_value());
  CHECK(engine.network().timepoints.find("B") == TimepointId{1});
  CHECK(engine.timepoint("D") == 2);
}

TEST_CASE("incremental: names come and go from the index in any order of its probes") {
  // Many names in a small table: long probe runs, each removal shifting others back.
  Timepoints names;
  std::mt19937_64 rng(7);
  std::vector<std::string> added;
  for (int round = 0; round < 3000; ++round) {
    if (added.empty() || rng() % 3 != 0) {
      added.push_back("t" + std::to_string(rng() % 100000));
      const auto before = names.size();
      names.intern(added.back());
      if (names.size() == before) added.pop_back();
    } else {
      names.pop_back();
      added.pop_back();
    }
    if (round % 97 == 0) {
      for (TimepointId v = 0; v < added.size(); ++v) REQUIRE(names.find(added[v]) == v);
    }
  }
  for (TimepointId v = 0; v < added.size(); ++v) CHECK(names.find(added[v]) == v);
  CHECK(!names.find("nobody").has_value());
}
