// A FOON's arrays handed out as views (for the pack writer) and taken in (from the pack
// reader, once checked).

#include "foon/core/foon.h"

namespace foon {
namespace {

template <class T>
Column<T> viewed(const Column<T>& column) {
  Column<T> view;
  view.view(column.data(), column.size());
  return view;
}

FoonIndex viewed(const FoonIndex& index) {
  return {viewed(index.lowered),        viewed(index.node_objects),   viewed(index.object_nodes),
          viewed(index.object_slots),   viewed(index.object_hashes),  viewed(index.unit_object_begin),
          viewed(index.unit_objects),   viewed(index.producer_begin), viewed(index.producers),
          viewed(index.consumer_begin), viewed(index.consumers)};
}

}  // namespace

FoonArrays Foon::arrays() const {
  const LabelArrays& labels = labels_.arrays();
  FoonArrays arrays{{viewed(labels.bytes), viewed(labels.ends), viewed(labels.slots)},
                    viewed(nodes_),
                    viewed(states_),
                    viewed(ingredients_),
                    viewed(motions_),
                    viewed(units_),
                    viewed(unit_nodes_),
                    viewed(comments_),
                    viewed(source_begin_),
                    viewed(sources_),
                    viewed(demonstrations_),
                    {},
                    indexed_};
  if (indexed_) arrays.index = viewed(index_);
  return arrays;
}

void Foon::adopt(FoonArrays arrays, std::shared_ptr<const void> mapping) {
  labels_ = LabelTable(std::move(arrays.labels));
  nodes_ = std::move(arrays.nodes);
  states_ = std::move(arrays.states);
  ingredients_ = std::move(arrays.ingredients);
  motions_ = std::move(arrays.motions);
  units_ = std::move(arrays.units);
  unit_nodes_ = std::move(arrays.unit_nodes);
  comments_ = std::move(arrays.comments);
  source_begin_ = std::move(arrays.source_begin);
  sources_ = std::move(arrays.sources);
  demonstrations_ = std::move(arrays.demonstrations);
  index_ = std::move(arrays.index);
  indexed_ = arrays.indexed;
  identified_units_ = indexed_ ? units_.size() : 0;
  mapping_ = std::move(mapping);
  // What building kept is of the arrays replaced: none of it holds for these.
  node_slots_.clear();
  motion_slots_.clear();
  node_hashes_.clear();
  recent_nodes_.clear();
  extra_sources_.clear();
  for (auto* lines : {&motion_lines_, &node_lines_, &state_line_begin_, &state_lines_}) lines->clear();
  keep_lines_ = false;
}

}  // namespace foon
