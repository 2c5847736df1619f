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

/// The first fault met, if any: once there is one, the other checks add nothing.
class FirstFault {
 public:
  void label(std::string_view label, bool tabs_allowed) {
    if (what_) return;
    if (const auto why = field_fault(label, tabs_allowed)) {
      what_ = "the label \"" + shown(label, tabs_allowed) + "\": it " + *why;
    }
  }
  /// An object, a state and a motion have a label that is not blank.
  void named(const Foon& foon, LabelId id, const char* what) {
    if (!what_ && (id == no_label || trim(foon.text(id)).empty())) what_ = std::string(what) + " without a label";
  }
  void not_empty(const Foon& foon, LabelId id, const char* what) {
    if (!what_ && id != no_label && trim(foon.text(id)).empty()) what_ = std::string("an empty ") + what;
  }
  /// The fields of nodes are separated by tabs in a text line.
  /// A comment is written as a line of its own, which must read back as a comment.
  void comment(std::string_view text) {
    if (!what_ && (text.empty() || text.front() != '#')) {
      what_ = "the comment \"" + shown(text, true) + "\": it does not start with '#', so it would read as a FOON line";
    }
  }
  void no_tab(const Foon& foon, LabelId id) {
    if (id != no_label && foon.text(id).find('\t') != std::string_view::npos) label(foon.text(id), false);
  }
  explicit operator bool() const { return what_.has_value(); }
  const std::optional<std::string>& what() const { return what_; }

 private:
  std::optional<std::string> what_;
};

}  // namespace

std::optional<std::string> label_fault(const Foon& foon) {
  FirstFault fault;
  // Every string the FOON holds, as a comment may (tabs allowed) ...
  const LabelTable& labels = foon.labels();
  for (LabelId id = 0; id < labels.size() && !fault; ++id) fault.label(labels[id], true);
  for (const auto* comments : {&foon.header_comments, &foon.trailing_comments}) {
    for (const auto& comment : *comments) {
      fault.label(comment, true);
      fault.comment(comment);
    }
  }
  for (std::size_t unit = 0; unit < foon.unit_count() && !fault; ++unit) {
    for (const LabelId comment : foon.comments(unit)) fault.comment(foon.text(comment));
  }
  // ... and then the fields of nodes and motions.
  for (std::uint32_t n = 0; n < foon.node_count() && !fault; ++n) {
    const NodeRecord& node = foon.node(n);
    fault.named(foon, node.label, "an object");
    fault.no_tab(foon, node.label);
    fault.no_tab(foon, node.marker);
    for (const StateRecord& state : foon.states(node)) {
      fault.named(foon, state.label, "a state");
      fault.no_tab(foon, state.label);
      fault.not_empty(foon, state.related, "related object");
      fault.no_tab(foon, state.related);
      for (const LabelId ingredient : foon.ingredients(state)) {
        fault.not_empty(foon, ingredient, "ingredient");
        fault.no_tab(foon, ingredient);
      }
    }
  }
  for (std::size_t unit = 0; unit < foon.unit_count() && !fault; ++unit) {
    const MotionRecord& motion = foon.motion(unit);
    if (!motion.composite) fault.named(foon, motion.label, "a motion");
    fault.no_tab(foon, motion.label);
    for (std::uint8_t t = 0; t < motion.time_count && t < 2; ++t) fault.no_tab(foon, motion.times[t]);
    fault.no_tab(foon, motion.actor);
    fault.no_tab(foon, motion.success_rate);
  }
  return fault.what();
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
