#pragma once
/// Every label a unit uses, in the order FOON text writes them, for the merge's passes
/// (normalising, ids, rules, the census) and the vocabulary of a merged FOON.

#include <cstddef>
#include <cstdint>

#include "foon/core/foon.h"
#include "foon/merge/labels.h"  // LabelKind

namespace foon::merge {

/// One label somewhere in a unit, in the order they are written: each object's label,
/// then each of its states' label, related object and ingredients; the motion after the
/// inputs. `id` is the node's id for labels written on their own line (objects, states,
/// motions); has_id is false for related objects and ingredients. names_node: the label
/// of an object node (not a related object or an ingredient).
struct LabelUse {
  LabelKind kind;
  LabelId label;
  bool has_id;
  std::int64_t id;
  std::size_t line;
  bool names_node = false;
};

template <class Visit>
void for_each_label(const Foon& foon, std::size_t unit, Visit visit) {
  const Ids node_lines = foon.node_lines(unit);
  const Ids state_lines = foon.state_lines(unit);
  std::size_t node_index = 0, state_index = 0;
  const auto visit_node = [&](std::uint32_t index) {
    const NodeRecord& node = foon.node(index);
    const std::size_t line = node_index < node_lines.size() ? node_lines[node_index] : 0;
    ++node_index;
    visit(LabelUse{LabelKind::object, node.label, node.id != no_id, node.id, line, true});
    for (const StateRecord& state : foon.states(node)) {
      const std::size_t at = state_index < state_lines.size() ? state_lines[state_index] : 0;
      ++state_index;
      visit(LabelUse{LabelKind::state, state.label, state.id != no_id, state.id, at});
      if (state.related != no_label) visit(LabelUse{LabelKind::object, state.related, false, no_id, at});
      for (const LabelId ingredient : foon.ingredients(state)) {
        visit(LabelUse{LabelKind::object, ingredient, false, no_id, at});
      }
    }
  };
  for (const auto node : foon.input_nodes(unit)) visit_node(node);
  const MotionRecord& motion = foon.motion(unit);
  visit(LabelUse{LabelKind::motion, motion.label, motion.id != no_id, motion.id, foon.motion_line(unit)});
  for (const auto node : foon.output_nodes(unit)) visit_node(node);
}

}  // namespace foon::merge
