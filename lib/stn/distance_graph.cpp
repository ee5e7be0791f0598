#include "stn/distance_graph.hpp"

namespace stn {

DistanceGraph distance_graph(const Network& network) {
  std::size_t arc_count = 0;
  for (const auto& c : network.constraints) arc_count += c.upper.has_value() + c.lower.has_value();
  const auto n = static_cast<std::uint32_t>(network.timepoints.size());
  return group_by_tail(n, arc_count, [&](auto&& visit) {
    for (std::uint32_t i = 0; i < network.constraints.size(); ++i) {
      const auto& c = network.constraints[i];
      if (c.upper) visit(c.from, Arc{c.to, ArcSource::upper_of(i), *c.upper});
      if (c.lower) visit(c.to, Arc{c.from, ArcSource::lower_of(i), negate(*c.lower)});
    }
  });
}

DistanceGraph reversed(const DistanceGraph& graph) {
  return group_by_tail(graph.size(), graph.arcs.size(), [&](auto&& visit) {
    for (TimepointId tail = 0; tail < graph.size(); ++tail) {
      for (const auto& arc : graph.out(tail)) visit(arc.head, Arc{tail, arc.source, arc.weight});
    }
  });
}

}  // namespace stn
