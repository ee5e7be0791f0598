#include "stn/network.hpp"

#include "stn/error.hpp"

namespace stn {

Timepoints& Timepoints::operator=(const Timepoints& other) {
  if (this != &other) *this = Timepoints(other);
  return *this;
}

void Timepoints::index() const {
  if (indexed_ == names_.size()) return;
  // Reserve only for a large batch (bulk-loaded names): per name, it would rehash again and again.
  if (names_.size() - indexed_ > ids_.size()) ids_.reserve(names_.size());
  for (; indexed_ < names_.size(); ++indexed_)
    ids_.emplace(names_[indexed_], static_cast<TimepointId>(indexed_));
}

TimepointId Timepoints::intern(std::string_view name) {
  index();
  if (const auto it = ids_.find(name); it != ids_.end()) return it->second;
  return append_new(std::string(name));
}

TimepointId Timepoints::append_new(std::string name) {
  names_.push_back(std::move(name));
  return static_cast<TimepointId>(names_.size() - 1);
}

std::optional<TimepointId> Timepoints::find(std::string_view name) const {
  index();
  if (const auto it = ids_.find(name); it != ids_.end()) return it->second;
  return std::nullopt;
}

std::string Network::describe(std::size_t constraint) const {
  if (const auto* a = annotation(constraint); a != nullptr && !a->id.empty())
    return quote_name(a->id);
  const auto& c = constraints[constraint];
  return "#" + std::to_string(constraint) + " (" + timepoints.name(c.from) + " -> " +
         timepoints.name(c.to) + ")";
}

std::optional<std::size_t> Network::rescale(int new_decimals) {
  const int extra = new_decimals - decimals;
  const auto scaled = [extra](std::optional<Ticks> bound) -> std::optional<std::optional<Ticks>> {
    if (!bound) return std::optional<Ticks>{};
    const auto value = checked_scale(*bound, extra);
    if (!value || *value == INT64_MIN) return std::nullopt;
    return value;
  };
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    if (!scaled(constraints[i].lower) || !scaled(constraints[i].upper)) return i;
  }
  for (auto& c : constraints) c.lower = *scaled(c.lower), c.upper = *scaled(c.upper);
  decimals = new_decimals;
  return std::nullopt;
}

void Network::add(const Constraint& constraint, Annotation annotation) {
  const bool annotated =
      !annotation.id.empty() || !annotation.label.empty() || !annotation.meta.empty();
  if (annotated || !annotations.empty()) {
    annotations.resize(constraints.size());
    annotations.push_back(std::move(annotation));
  }
  constraints.push_back(constraint);
}

}  // namespace stn
