#pragma once
/// Results as networks over the input's timepoints: each pair's constraint oriented like the
/// input's constraint on that pair, carrying its id, label and meta.

#include <vector>

#include "stn/apsp.hpp"
#include "stn/minimize.hpp"
#include "stn/network.hpp"
#include "stn/output.hpp"

namespace stn {

/// Names result edges after the input's constraints on the same pair of timepoints.
class PairNaming {
 public:
  explicit PairNaming(const Network& input);
  PairNaming(const PairNaming&) = delete;
  PairNaming& operator=(const PairNaming&) = delete;
  ~PairNaming() = default;

  /// `t(b) - t(a) <= forward` and `t(a) - t(b) <= backward` as one constraint: a -> b with
  /// bounds [-backward, forward], or b -> a when the input orients the pair that way; with the
  /// annotation of the input's first constraint on {a, b}, if any.
  [[nodiscard]] std::pair<Constraint, const Annotation*> named(TimepointId a, TimepointId b,
                                                               std::optional<Ticks> forward,
                                                               std::optional<Ticks> backward) const;

 private:
  [[nodiscard]] std::optional<std::uint32_t> first(TimepointId a, TimepointId b) const;
  const Network& input_;
  /// Per timepoint, its neighbours in the input with the first constraint to each, sorted by
  /// neighbour: a lookup is a binary search in one short list.
  std::vector<std::uint32_t> begin_;
  std::vector<std::pair<TimepointId, std::uint32_t>> neighbours_;
};

/// The minimal dispatchable network as STN JSON: the input's header, one constraint per pair
/// with a kept arc (an unkept direction is null), in the order of `minimal.arcs`.
[[nodiscard]] Network minimal_network(const Network& input, const MinimalNetwork& minimal);

/// Streams the minimal network (APSP) as STN JSON: one constraint per pair i < j with a finite
/// bound either way.
void write_apsp_json(Output& out, const Network& input, const DistanceMatrix& distances);

/// The matrix as the textbooks print it: rows from, columns to, `inf` where unbounded.
void write_apsp_table(Output& out, const Network& input, const DistanceMatrix& distances);

}  // namespace stn
