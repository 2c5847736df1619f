#include "foon/graph.h"

#include <algorithm>

namespace foon {

Foon::Foon(Foon&& other) noexcept { *this = std::move(other); }

Foon& Foon::operator=(Foon&& other) noexcept {
  model_ = other.model_;
  units_ = std::move(other.units_);
  index_.graph.swap(other.index_.graph);
  index_.objects = std::move(other.index_.objects);
  index_.object_vertices = std::move(other.index_.object_vertices);
  index_.motion_vertices = std::move(other.index_.motion_vertices);
  index_.by_key = std::move(other.index_.by_key);
  indexed_units_ = other.indexed_units_;
  header_comments = std::move(other.header_comments);
  trailing_comments = std::move(other.trailing_comments);
  leading_separator = other.leading_separator;
  return *this;
}

std::size_t Foon::add_unit(FunctionalUnit unit) {
  units_.push_back(std::move(unit));
  return units_.size() - 1;
}

void Foon::add_units(std::vector<FunctionalUnit> units) {
  if (units_.empty()) {
    units_ = std::move(units);
    return;
  }
  units_.reserve(units_.size() + units.size());
  for (auto& unit : units) units_.push_back(std::move(unit));
}

std::vector<FunctionalUnit> Foon::release_units() {
  std::vector<FunctionalUnit> units = std::move(units_);
  units_.clear();
  index_ = Index{};
  indexed_units_ = 0;
  return units;
}

const Foon::Index& Foon::index() const {
  while (indexed_units_ < units_.size()) index_unit(indexed_units_++);
  return index_;
}

std::size_t Foon::intern_object(std::size_t unit, bool output, std::size_t position) const {
  const FunctionalUnit& u = units_[unit];
  const ObjectNode& object = output ? u.outputs[position] : u.inputs[position];
  index_.key_buffer.clear();
  append_object_key(object, model_, index_.key_buffer);
  if (const auto found = index_.by_key.find(index_.key_buffer); found != index_.by_key.end()) return found->second;
  const std::size_t index = index_.objects.size();
  index_.by_key.emplace(index_.key_buffer, index);
  index_.objects.push_back({unit, output, position});
  index_.object_vertices.push_back(boost::add_vertex(NodeProperties{NodeKind::object, index}, index_.graph));
  return index;
}

void Foon::index_unit(std::size_t unit) const {
  const Vertex motion = boost::add_vertex(NodeProperties{NodeKind::motion, unit}, index_.graph);
  index_.motion_vertices.push_back(motion);
  // An object listed twice on one side of a unit gets one edge.
  std::vector<std::size_t> seen;
  for (std::size_t i = 0; i < units_[unit].inputs.size(); ++i) {
    const auto object = intern_object(unit, false, i);
    if (std::find(seen.begin(), seen.end(), object) != seen.end()) continue;
    seen.push_back(object);
    boost::add_edge(index_.object_vertices[object], motion, index_.graph);
  }
  seen.clear();
  for (std::size_t i = 0; i < units_[unit].outputs.size(); ++i) {
    const auto object = intern_object(unit, true, i);
    if (std::find(seen.begin(), seen.end(), object) != seen.end()) continue;
    seen.push_back(object);
    boost::add_edge(motion, index_.object_vertices[object], index_.graph);
  }
}

const ObjectNode& Foon::object(std::size_t i) const {
  const ObjectPlace& place = index().objects[i];
  const FunctionalUnit& unit = units_[place.unit];
  return place.output ? unit.outputs[place.position] : unit.inputs[place.position];
}

std::optional<std::size_t> Foon::find_object(const ObjectNode& object) const {
  return find_object_by_key(object_key(object, model_));
}

std::optional<std::size_t> Foon::find_object_by_key(const std::string& key) const {
  const auto& by_key = index().by_key;
  const auto it = by_key.find(key);
  if (it == by_key.end()) return std::nullopt;
  return it->second;
}

std::vector<std::size_t> Foon::sources_of(Vertex vertex) const {
  const Graph& graph = index().graph;
  std::vector<std::size_t> sources;
  for (auto [e, end] = boost::in_edges(vertex, graph); e != end; ++e) sources.push_back(graph[boost::source(*e, graph)].index);
  return sources;
}

std::vector<std::size_t> Foon::targets_of(Vertex vertex) const {
  const Graph& graph = index().graph;
  std::vector<std::size_t> targets;
  for (auto [e, end] = boost::out_edges(vertex, graph); e != end; ++e) targets.push_back(graph[boost::target(*e, graph)].index);
  return targets;
}

std::vector<std::size_t> Foon::unit_inputs(std::size_t unit) const { return sources_of(motion_vertex(unit)); }
std::vector<std::size_t> Foon::unit_outputs(std::size_t unit) const { return targets_of(motion_vertex(unit)); }
std::vector<std::size_t> Foon::producers(std::size_t object) const { return sources_of(object_vertex(object)); }
std::vector<std::size_t> Foon::consumers(std::size_t object) const { return targets_of(object_vertex(object)); }

}  // namespace foon
