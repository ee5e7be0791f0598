#include "stn/result_network.hpp"

#include <algorithm>
#include <unordered_map>

#include "stn/json_writer.hpp"

namespace stn {

namespace {

std::optional<Ticks> negated(std::optional<Ticks> bound) {
  return bound ? std::optional<Ticks>(negate(*bound)) : std::nullopt;
}

}  // namespace

PairNaming::PairNaming(const Network& input)
    : input_(input), begin_(input.timepoints.size() + 1, 0) {
  for (const auto& c : input.constraints) ++begin_[c.from + 1], ++begin_[c.to + 1];
  for (std::size_t v = 1; v < begin_.size(); ++v) begin_[v] += begin_[v - 1];
  neighbours_.resize(begin_.back());
  auto next = begin_;
  for (std::uint32_t i = 0; i < input.constraints.size(); ++i) {
    const auto& c = input.constraints[i];
    neighbours_[next[c.from]++] = {c.to, i};
    neighbours_[next[c.to]++] = {c.from, i};
  }
  for (std::size_t v = 0; v + 1 < begin_.size(); ++v) {
    std::sort(neighbours_.begin() + begin_[v], neighbours_.begin() + begin_[v + 1]);
  }
}

std::optional<std::uint32_t> PairNaming::first(TimepointId a, TimepointId b) const {
  const auto end = neighbours_.begin() + begin_[a + 1];
  const auto it = std::lower_bound(neighbours_.begin() + begin_[a], end,
                                   std::pair<TimepointId, std::uint32_t>{b, 0});
  return it != end && it->first == b ? std::optional<std::uint32_t>(it->second) : std::nullopt;
}

std::pair<Constraint, const Annotation*> PairNaming::named(TimepointId a, TimepointId b,
                                                           std::optional<Ticks> forward,
                                                           std::optional<Ticks> backward) const {
  const auto index = first(a, b);
  const auto* annotation = index ? input_.annotation(*index) : nullptr;
  if (index && input_.constraints[*index].from == b && a != b)
    return {{b, a, negated(forward), backward}, annotation};
  return {{a, b, negated(backward), forward}, annotation};
}

Network minimal_network(const Network& input, const MinimalNetwork& minimal) {
  Network result;
  result.name = input.name;
  result.units = input.units;
  result.origin = input.origin;
  result.decimals = input.decimals;
  result.timepoints = input.timepoints;
  result.meta = input.meta;
  const PairNaming naming(input);
  // Pair each arc with its reverse, if kept; the first of the two to appear places the pair.
  std::unordered_map<std::uint64_t, Ticks> weight;
  for (const auto& arc : minimal.arcs)
    weight.emplace((std::uint64_t{arc.from} << 32) | arc.to, arc.weight);
  const auto kept = [&](TimepointId a, TimepointId b) -> std::optional<Ticks> {
    const auto it = weight.find((std::uint64_t{a} << 32) | b);
    return it == weight.end() ? std::nullopt : std::optional<Ticks>(it->second);
  };
  for (const auto& arc : minimal.arcs) {
    const auto reverse = kept(arc.to, arc.from);
    if (reverse && (arc.to < arc.from)) continue;  // placed with its reverse already
    const auto [constraint, annotation] = naming.named(arc.from, arc.to, arc.weight, reverse);
    result.add(constraint, annotation ? *annotation : Annotation{});
  }
  return result;
}

void write_apsp_json(Output& out, const Network& input, const DistanceMatrix& d) {
  const PairNaming naming(input);
  JsonNetworkWriter writer(out, input);
  for (TimepointId i = 0; i < d.size(); ++i) {
    for (TimepointId j = i + 1; j < d.size(); ++j) {
      const auto forward = d.at(i, j), backward = d.at(j, i);
      if (forward || backward) {
        const auto [constraint, annotation] = naming.named(i, j, forward, backward);
        writer.constraint(constraint, annotation);
      }
    }
  }
  writer.finish();
}

void write_apsp_table(Output& out, const Network& input, const DistanceMatrix& d) {
  const auto n = d.size();
  const auto cell = [&](TimepointId i, TimepointId j) {
    const auto distance = d.at(i, j);
    return distance ? input.format(*distance) : std::string("inf");
  };
  std::size_t width = 0;
  for (TimepointId i = 0; i < n; ++i) {
    width = std::max(width, input.timepoints.name(i).size());
    for (TimepointId j = 0; j < n; ++j) width = std::max(width, cell(i, j).size());
  }
  const auto row = [&](std::string head, auto text_of) {
    std::string line = head.append(width + 2 - head.size(), ' ');
    for (TimepointId j = 0; j < n; ++j) {
      auto text = text_of(j);
      line += j + 1 < n ? text.append(width + 2 - text.size(), ' ') : text;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  };
  row("", [&](TimepointId j) { return input.timepoints.name(j); });
  for (TimepointId i = 0; i < n; ++i)
    row(input.timepoints.name(i), [&](TimepointId j) { return cell(i, j); });
}

}  // namespace stn
