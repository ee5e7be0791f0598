#include "stn/network.hpp"

#include "stn/error.hpp"

namespace stn {

Timepoints::Timepoints(const Timepoints& other) {
  ids_.reserve(other.size());
  for (const auto* name : other.names_) intern(*name);
}

Timepoints& Timepoints::operator=(const Timepoints& other) {
  if (this != &other) *this = Timepoints(other);
  return *this;
}

TimepointId Timepoints::intern(std::string_view name) {
  if (const auto it = ids_.find(name); it != ids_.end()) return it->second;
  const auto id = static_cast<TimepointId>(names_.size());
  const auto [it, inserted] = ids_.emplace(std::string(name), id);
  names_.push_back(&it->first);
  return id;
}

std::optional<TimepointId> Timepoints::find(std::string_view name) const {
  if (const auto it = ids_.find(name); it != ids_.end()) return it->second;
  return std::nullopt;
}

std::string Network::describe(std::size_t constraint) const {
  if (const auto* a = annotation(constraint); a != nullptr && !a->id.empty()) return quote_name(a->id);
  const auto& c = constraints[constraint];
  return "#" + std::to_string(constraint) + " (" + timepoints.name(c.from) + " -> " +
         timepoints.name(c.to) + ")";
}

void Network::add(const Constraint& constraint, Annotation annotation) {
  const bool annotated = !annotation.id.empty() || !annotation.label.empty() || !annotation.meta.empty();
  if (annotated || !annotations.empty()) {
    annotations.resize(constraints.size());
    annotations.push_back(std::move(annotation));
  }
  constraints.push_back(constraint);
}

}  // namespace stn
