// The ids of the labels a FOON's nodes have none for, given before writing (writers.h).

#include <stdexcept>
#include <string>

#include "foon/formats/writers.h"

namespace foon {

void assign_ids(const Foon& foon, Format format, Vocabulary& vocabulary) {
  // In the order the writers meet them (each unit's inputs, its motion, its outputs; an
  // object before its states), so that new ids come in the order of the file.
  const auto object = [&](const NodeRecord& node) {
    if (node.id == no_id) vocabulary.assign(VocabularyKind::object, std::string(foon.text(node.label)));
    for (const auto& state : foon.states(node)) {
      if (state.id == no_id) vocabulary.assign(VocabularyKind::state, std::string(foon.text(state.label)));
    }
  };
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    for (const auto node : foon.input_nodes(unit)) object(foon.node(node));
    const MotionRecord& motion = foon.motion(unit);
    if (motion.id == no_id) {
      // JSON, as FGA's, names a composite motion with its '*'; the lab's text after it.
      const bool starred = format == Format::json && motion.composite;
      vocabulary.assign(VocabularyKind::motion, std::string(foon.text(motion.label)) + (starred ? "*" : ""));
    }
    for (const auto node : foon.output_nodes(unit)) object(foon.node(node));
  }
}

long written_id(const Vocabulary& vocabulary, VocabularyKind kind, const std::string& label) {
  if (const auto id = vocabulary.id_of(kind, label)) return *id;
  throw std::logic_error("the " + vocabulary_kind_name(kind) + " label '" + label +
                         "' has no id: call assign_ids before writing");
}

}  // namespace foon
