#include "foon/graph.h"

#include <algorithm>

namespace foon {

Foon::Foon(Foon&& other) noexcept { *this = std::move(other); }

Foon& Foon::operator=(Foon&& other) noexcept {
  model_ = other.model_;
  graph_.swap(other.graph_);
  units_ = std::move(other.units_);
  objects_ = std::move(other.objects_);
  object_vertices_ = std::move(other.object_vertices_);
  motion_vertices_ = std::move(other.motion_vertices_);
  object_index_ = std::move(other.object_index_);
  key_buffer_ = std::move(other.key_buffer_);
  header_comments = std::move(other.header_comments);
  trailing_comments = std::move(other.trailing_comments);
  leading_separator = other.leading_separator;
  return *this;
}

std::size_t Foon::intern_object(const ObjectNode& object) {
  key_buffer_.clear();
  append_object_key(object, model_, key_buffer_);
  if (const auto found = object_index_.find(key_buffer_); found != object_index_.end()) return found->second;
  const std::size_t index = objects_.size();
  object_index_.emplace(key_buffer_, index);
  objects_.push_back(object);
  object_vertices_.push_back(boost::add_vertex(NodeProperties{NodeKind::object, index}, graph_));
  return index;
}

std::size_t Foon::add_unit(FunctionalUnit unit) {
  const std::size_t index = units_.size();
  const Vertex motion = boost::add_vertex(NodeProperties{NodeKind::motion, index}, graph_);
  motion_vertices_.push_back(motion);
  // An object listed twice on one side of a unit gets one edge.
  std::vector<std::size_t> seen;
  for (const auto& input : unit.inputs) {
    const auto object = intern_object(input);
    if (std::find(seen.begin(), seen.end(), object) != seen.end()) continue;
    seen.push_back(object);
    boost::add_edge(object_vertices_[object], motion, graph_);
  }
  seen.clear();
  for (const auto& output : unit.outputs) {
    const auto object = intern_object(output);
    if (std::find(seen.begin(), seen.end(), object) != seen.end()) continue;
    seen.push_back(object);
    boost::add_edge(motion, object_vertices_[object], graph_);
  }
  units_.push_back(std::move(unit));
  return index;
}

std::optional<std::size_t> Foon::find_object(const ObjectNode& object) const {
  return find_object_by_key(object_key(object, model_));
}

std::optional<std::size_t> Foon::find_object_by_key(const std::string& key) const {
  const auto it = object_index_.find(key);
  if (it == object_index_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::size_t> Foon::unit_inputs(std::size_t unit) const {
  std::vector<std::size_t> objects;
  for (auto [e, end] = boost::in_edges(motion_vertices_[unit], graph_); e != end; ++e) {
    objects.push_back(graph_[boost::source(*e, graph_)].index);
  }
  return objects;
}

std::vector<std::size_t> Foon::unit_outputs(std::size_t unit) const {
  std::vector<std::size_t> objects;
  for (auto [e, end] = boost::out_edges(motion_vertices_[unit], graph_); e != end; ++e) {
    objects.push_back(graph_[boost::target(*e, graph_)].index);
  }
  return objects;
}

std::vector<std::size_t> Foon::producers(std::size_t object) const {
  std::vector<std::size_t> units;
  for (auto [e, end] = boost::in_edges(object_vertices_[object], graph_); e != end; ++e) {
    units.push_back(graph_[boost::source(*e, graph_)].index);
  }
  return units;
}

std::vector<std::size_t> Foon::consumers(std::size_t object) const {
  std::vector<std::size_t> units;
  for (auto [e, end] = boost::out_edges(object_vertices_[object], graph_); e != end; ++e) {
    units.push_back(graph_[boost::target(*e, graph_)].index);
  }
  return units;
}

}  // namespace foon
