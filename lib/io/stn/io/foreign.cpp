#include "stn/io/foreign.hpp"

#include <algorithm>

namespace stn {
inline namespace STN_TICKS {

namespace {

class RecordedLines final : public ConstraintSource {
 public:
  RecordedLines(std::string name, std::vector<std::uint64_t> lines)
      : name_(std::move(name)), lines_(std::move(lines)) {}

  std::vector<std::string> where(std::span<const std::uint32_t> constraints) const override {
    std::vector<std::string> found;
    for (const auto c : constraints) {
      const bool known = c < lines_.size() && lines_[c] != 0;
      found.push_back(known ? name_ + ":" + std::to_string(lines_[c]) : std::string());
    }
    return found;
  }

 private:
  std::string name_;
  std::vector<std::uint64_t> lines_;
};

}  // namespace

namespace {
constexpr std::string_view kZRule = "at or after Z (the CSTNU Tool's rule)";
}  // namespace

bool made_by_z_rule(const Network& network, std::size_t i) {
  const auto* annotation = network.annotation(i);
  const auto& c = network.constraints[i];
  return annotation != nullptr && annotation->label == kZRule && c.lower == 0 && !c.upper &&
         network.timepoints.name(c.from) == "Z";
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

void apply_z_rule(Network& network, const ForeignOptions& options) {
  const auto z = network.timepoints.find("Z");
  if (!z) return;
  network.origin = *z;
  if (options.edges_only) return;
  Annotation rule;
  rule.label = kZRule;
  for (TimepointId v = 0; v < network.timepoints.size(); ++v) {
    if (v == *z) continue;
    network.add({*z, v, Ticks{0}, std::nullopt}, rule);
  }
}

std::shared_ptr<const ConstraintSource> recorded_lines(std::string name,
                                                       std::vector<std::uint64_t> lines) {
  return std::make_shared<RecordedLines>(std::move(name), std::move(lines));
}

void EventNames::count(const std::string& id, const std::string& name) {
  ++uses_[id];
  if (!name.empty() && name != id) ++uses_[name];
}

const std::string& EventNames::declare(const std::string& id, const std::string& name,
                                       Place place) {
  const bool unique = !name.empty() && (name == id || uses_[name] == 1);
  const auto [it, first] = names_.emplace(id, unique ? name : id);
  if (!first) throw Error("event " + quote_name(id) + " is declared twice", place);
  return it->second;
}

const std::string& EventNames::of(const std::string& id) const {
  const auto it = names_.find(id);
  return it == names_.end() ? id : it->second;
}

void ConstraintIds::add(const std::string& id, Place place) {
  const auto [it, first] = lines_.emplace(id, place.line);
  if (!first) {
    throw Error("constraint id " + quote_name(id) + " is used twice (first on line " +
                    std::to_string(it->second) + ")",
                place);
  }
}

TimepointId DeclaredNames::declare(Network& network, const std::string& name, Place place) {
  const auto [it, first] = lines_.emplace(name, place.line);
  if (!first) {
    throw Error("timepoint " + quote_name(name) + " is declared twice (first on line " +
                    std::to_string(it->second) + ")",
                place);
  }
  return network.timepoints.intern(name);
}

TimepointId DeclaredNames::find(const Network& network, std::string_view name, Place place) {
  if (const auto id = network.timepoints.find(name)) return *id;
  throw Error(
      "timepoint " + quote_name(name) + " is not declared" + network.timepoints.did_you_mean(name),
      place);
}

Dropped dropped_annotations(const Network& network, Holds holds) {
  std::size_t ids = 0, labels = 0, metas = 0;
  for (std::size_t i = 0; i < network.annotations.size(); ++i) {
    const auto& a = network.annotations[i];
    ids += a.id.empty() ? 0 : 1;
    labels += a.label.empty() || (holds.z_rule && made_by_z_rule(network, i)) ? 0 : 1;
    metas += a.meta.empty() ? 0 : 1;
  }
  Dropped dropped;
  const auto count = [&](std::size_t n, const char* what) {
    if (n > 0)
      left_out(dropped, std::string(what) + " of " + std::to_string(n) +
                            (n == 1 ? " constraint" : " constraints"));
  };
  if (!holds.ids) count(ids, "the ids");
  if (!holds.labels) count(labels, "the labels");
  count(metas, "the meta");
  if (!holds.contingent) count(network.contingent_count(), "the contingent marks");
  if (!holds.name && !network.name.empty()) left_out(dropped, "the network's name");
  if (!holds.units && !network.units.empty())
    left_out(dropped, "the units " + quote_name(network.units));
  if (!network.meta.empty()) left_out(dropped, "the network's meta");
  return dropped;
}

void left_out(Dropped& dropped, const std::string& what) {
  dropped.push_back("not written (the format cannot hold it): " + what);
}

void note_z_rule(const Network& network, Dropped& dropped) {
  const auto z = network.timepoints.find("Z");
  if (!z) return;
  std::vector<char> ruled(network.timepoints.size(), 0);
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    if (made_by_z_rule(network, i)) ruled[network.constraints[i].to] = 1;
  }
  const auto free = static_cast<std::size_t>(std::count(ruled.begin(), ruled.end(), 0)) - 1;
  if (free == 0) return;
  dropped.push_back("read back as the CSTNU Tool reads it, " + std::to_string(free) +
                    (free == 1 ? " timepoint is" : " timepoints are") +
                    " put at or after Z, which this network does not say (read it back with "
                    "--edges-only to keep the network as it is)");
}

void note_integer_ticks(const Network& network, Dropped& dropped) {
  if (network.decimals == 0) return;
  left_out(dropped, "the scale: bounds are written as integer ticks of 10^-" +
                        std::to_string(network.decimals) + " units (the format holds integers)");
}

void note_origin_not(const Network& network, const std::string& root, Dropped& dropped) {
  if (network.origin && network.timepoints.name(*network.origin) != root) {
    left_out(dropped, "the origin " + quote_name(network.timepoints.name(*network.origin)) +
                          " (the format's origin is a timepoint named " + root + ")");
  }
}

}  // namespace STN_TICKS
}  // namespace stn
