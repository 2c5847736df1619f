#include "foon/formats/label_check.h"

#include "foon/formats/label_rule.h"
#include "foon/util/diagnostics.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

/// The label with each character the rule refuses written as "<U+0085>" (a bad byte as
/// "<0xFF>"), so that the message itself holds nothing a terminal or a log would obey.
std::string shown(std::string_view label, bool tabs_allowed) {
  std::string out;
  while (const auto fault = find_char_fault(label, tabs_allowed)) {
    out += label.substr(0, fault->offset);
    out += "<" +
           (fault->valid_utf8 ? code_point_text(fault->code_point)
                              : hex_byte(static_cast<unsigned char>(label[fault->offset]))) +
           ">";
    std::size_t length = 1;
    while (fault->valid_utf8 && fault->offset + length < label.size() &&
           (static_cast<unsigned char>(label[fault->offset + length]) & 0xC0) == 0x80) {
      ++length;
    }
    label.remove_prefix(fault->offset + length);
  }
  return out + std::string(label);
}

/// Thrown inside label_fault at the first fault, with what it is.
struct Fault {
  std::string what;
};

void check(std::string_view label, bool tabs_allowed) {
  if (const auto why = field_fault(label, tabs_allowed)) {
    throw Fault{"the label \"" + shown(label, tabs_allowed) + "\": it " + *why};
  }
}

void check_all(const Foon& foon) {
  // Every string the FOON holds, as a comment may (tabs allowed) ...
  const LabelTable& labels = foon.labels();
  for (LabelId id = 0; id < labels.size(); ++id) check(labels[id], true);
  for (const auto& comment : foon.header_comments) check(comment, true);
  for (const auto& comment : foon.trailing_comments) check(comment, true);
  // ... and then the fields of nodes, which are separated by tabs in a text line; an
  // object, a state and a motion have a label that is not blank.
  const auto named = [&](LabelId id, const char* what) {
    if (id == no_label || trim(foon.text(id)).empty()) throw Fault{std::string(what) + " without a label"};
  };
  const auto not_empty = [&](LabelId id, const char* what) {
    if (id != no_label && trim(foon.text(id)).empty()) throw Fault{std::string("an empty ") + what};
  };
  const auto no_tab = [&](LabelId id) {
    if (id != no_label && foon.text(id).find('\t') != std::string_view::npos) check(foon.text(id), false);
  };
  for (std::uint32_t n = 0; n < foon.node_count(); ++n) {
    const NodeRecord& node = foon.node(n);
    named(node.label, "an object");
    no_tab(node.label);
    no_tab(node.marker);
    for (const StateRecord& state : foon.states(node)) {
      named(state.label, "a state");
      no_tab(state.label);
      not_empty(state.related, "related object");
      no_tab(state.related);
      for (const LabelId ingredient : foon.ingredients(state)) {
        not_empty(ingredient, "ingredient");
        no_tab(ingredient);
      }
    }
  }
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const MotionRecord& motion = foon.motion(unit);
    if (!motion.composite) named(motion.label, "a motion");
    no_tab(motion.label);
    for (std::uint8_t t = 0; t < motion.time_count && t < 2; ++t) no_tab(motion.times[t]);
    no_tab(motion.actor);
    no_tab(motion.success_rate);
  }
}

}  // namespace

std::optional<std::string> label_fault(const Foon& foon) {
  try {
    check_all(foon);
  } catch (const Fault& fault) {
    return fault.what;
  }
  return std::nullopt;
}

void check_labels(const Foon& foon) {
  if (const auto fault = label_fault(foon)) throw WriteError("cannot write " + *fault);
}

void check_composite_markers(const Foon& foon, const std::string& in) {
  for (std::size_t unit = 0; unit < foon.unit_count(); ++unit) {
    const MotionRecord& motion = foon.motion(unit);
    const std::string_view label = foon.text(motion.label);
    if (motion.composite && label.empty()) {
      throw WriteError("cannot write a composite motion without a label in " + in + ", where \"*\" alone is a label");
    }
    if (!motion.composite && label.size() > 1 && label.back() == '*') {
      throw WriteError("cannot write the motion \"" + shown(label, false) + "\" in " + in +
                       ", where a '*' ending a motion marks a composite unit (JSON or a pack can hold it)");
    }
  }
}

}  // namespace foon
