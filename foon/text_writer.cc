#include <sstream>

#include "foon/identity.h"
#include "foon/text_util.h"
#include "foon/writers.h"

namespace foon {

namespace {

class TextWriter {
 public:
  TextWriter(Format format, const WriteOptions& options)
      : format_(format),
        end_of_line_(options.crlf ? "\r\n" : "\n"),
        vocabulary_(options.vocabulary ? options.vocabulary : &own_vocabulary_) {}

  std::string write(const Foon& foon) {
    for (const auto& comment : foon.header_comments) line(comment);
    if (foon.leading_separator) line("//");
    for (const auto& unit : foon.units()) {
      for (const auto& comment : unit.comments_before) line(comment);
      for (const auto& input : unit.inputs) object(input);
      motion(unit.motion);
      for (const auto& output : unit.outputs) object(output);
      line("//");
    }
    for (const auto& comment : foon.trailing_comments) line(comment);
    return std::move(out_).str();
  }

 private:
  void line(const std::string& text) { out_ << text << end_of_line_; }

  std::string id(VocabularyKind kind, const std::optional<long>& written, const std::string& label) {
    if (format_ != Format::lab) return "";
    return std::to_string(written ? *written : vocabulary_->assign(kind, label));
  }

  void object(const ObjectNode& node) {
    if (format_ == Format::assignment) {
      assignment_object(node);
      return;
    }
    // What was not written (no flag in the assignment's files) is not invented, so that
    // every file writes back as it was read.
    std::string text = "O" + id(VocabularyKind::object, node.id, node.label) + "\t" + node.label;
    if (node.motion_flag || !node.marker.empty()) text += "\t" + std::to_string(node.motion_flag.value_or(0));
    if (!node.marker.empty()) text += "\t" + node.marker;
    line(text);
    for (const auto& state : node.states) {
      std::string s = "S" + id(VocabularyKind::state, state.id, state.label) + "\t" + state.label;
      if (state.related_object) s += "\t[" + *state.related_object + "]";
      if (state.ingredients) s += "\t{" + join(*state.ingredients, ",") + "}";
      line(s);
    }
  }

  /// The course's layout of an object in its model (plain states, then the ingredients,
  /// then the container), with the text as written: the model's lower-casing is for
  /// comparing, not for writing.
  void assignment_object(const ObjectNode& node) {
    line("O\t" + node.label);
    for (const auto& state : node.states) {
      if (state.is_plain()) line("S\t" + state.label);
    }
    const AssignmentExtras extras = assignment_extras(node);
    if (extras.ingredients) line("S\tcontains\t{" + join(*extras.ingredients, ",") + "}");
    if (extras.container) line("S\tin\t[" + *extras.container + "]");
  }

  void motion(const MotionNode& node) {
    if (format_ == Format::assignment) {
      line("M\t" + node.label);
      return;
    }
    std::string text = "M" + id(VocabularyKind::motion, node.id, node.label) + "\t" + node.label +
                       (node.composite ? "*" : "");
    for (const auto& field : node.time_fields) text += "\t" + field;
    if (!node.actor.empty() || !node.success_rate.empty()) {
      if (node.time_fields.empty()) text += format_ == Format::lab ? "\tAssumed\tAssumed" : "\t<Assumed>";
      text += "\t" + node.actor;
    }
    if (!node.success_rate.empty()) text += "\t" + node.success_rate;
    line(text);
  }

  Format format_;
  std::string end_of_line_;
  Vocabulary own_vocabulary_;
  Vocabulary* vocabulary_;
  std::ostringstream out_;
};

}  // namespace

std::string write_text(const Foon& foon, Format format, const WriteOptions& options) {
  return TextWriter(format, options).write(foon);
}

std::string write_foon(const Foon& foon, Format format, const WriteOptions& options) {
  switch (format) {
    case Format::json: return write_json(foon);
    case Format::json_lab: return write_json_lab(foon);
    case Format::dot: return write_dot(foon);
    default: return write_text(foon, format, options);
  }
}

}  // namespace foon
