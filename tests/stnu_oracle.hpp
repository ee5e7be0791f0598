#pragma once
/// Test helpers for STNUs: random small ones, and slow, obviously right answers.

#include <random>
#include <vector>

#include "oracle.hpp"
#include "stn/model/network.hpp"

namespace stn {
inline namespace STN_TICKS {
namespace test {

/// A random STNU of at most `max_timepoints` timepoints with up to 3 contingent links
/// (chains of links among them: a link may start at another's end) and random requirements
/// around a hidden schedule, loose or tight, so that both answers come up often.
[[nodiscard]] Network random_stnu(std::mt19937_64& rng, int max_timepoints);

/// random_stnu, then for one or two links (A, x, y, C) a timepoint X with t(C) - t(X) <= y - x
/// exactly, the distance where label removal turns (D(X) >= y - x), and a bound between X and
/// A: the instances where a checker that gets the boundary wrong answers wrong.
[[nodiscard]] Network random_boundary_stnu(std::mt19937_64& rng, int max_timepoints);

/// A tiny random STNU for the game: at most 3 executable timepoints and 2 contingent links
/// (lower bounds >= 1, so that no link ends in the tick it starts), small integer bounds.
[[nodiscard]] Network random_tiny_stnu(std::mt19937_64& rng);

/// Dynamic controllability by playing the game itself, on integer ticks 0..horizon: at each
/// tick nature ends any running links it may (and those at their upper bound), then the
/// executive, having seen that, executes any set of its timepoints; it wins if every
/// timepoint runs by the horizon and every requirement holds. Exhaustive, memoized: for
/// networks of a handful of timepoints. REQUIRES: every link's lower bound >= 1, at most 7
/// timepoints, horizon < 254.
[[nodiscard]] bool dc_by_game(const Network& network, int horizon);

/// Dynamic controllability by the closure of Morris & Muscettola (2005): the edge-generation
/// rules (no case, upper case, lower case, cross case, label removal) applied on matrices until
/// nothing changes; DC iff the AllMax projection of the result has no negative cycle.
[[nodiscard]] bool dc_by_closure(const Network& network);

/// Strong controllability by the vertices of the durations' box: one STN over the executable
/// timepoints holding every requirement at every combination of bounds (a requirement is
/// linear in the durations, so the vertices are the worst cases). Returns the consistency.
[[nodiscard]] bool sc_by_vertices(const Network& network);

/// Every requirement holds for `schedule` of the executable timepoints, at every vertex of the
/// durations' box (contingent timepoints at their activation plus the chosen bound).
[[nodiscard]] bool schedule_works_for_every_outcome(const Network& network,
                                                    const std::vector<Ticks>& schedule);

}  // namespace test
}  // namespace STN_TICKS
}  // namespace stn
