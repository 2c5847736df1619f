#pragma once
/// The JSON reader's class, shared by its two files: json_reader.cc (reading a document,
/// the value checks, and the lab's list of units) and json_document_reader.cc (this
/// library's {"functional_units": [...]} with its demonstrations).

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/formats/detail/json_locator.h"
#include "foon/formats/formats.h"
#include "foon/util/diagnostics.h"

namespace foon::detail {

using nlohmann::json;

class JsonReader {
 public:
  JsonReader(std::string_view text, const std::string& file_name, ObjectModel model)
      : text_(text), file_(file_name), video_(video_id_of(file_name)), result_{Foon(model), Format::json, {}} {
    result_.foon.keep_lines(true);
  }

  ReadResult read();

 private:
  void report(const std::string& pointer, Severity severity, std::string message);
  void report_at(TextPosition position, Severity severity, std::string message);
  void error_at(TextPosition position, std::string message);
  void error(const std::string& pointer, std::string message) { report(pointer, Severity::error, std::move(message)); }
  void warn(const std::string& pointer, std::string message) { report(pointer, Severity::warning, std::move(message)); }

  /// Warns about keys other than the known ones.
  void check_keys(const json& object, const std::string& pointer, std::initializer_list<const char*> known);

  std::optional<std::string> string_at(const json& object, const char* key, const std::string& pointer, bool required);

  /// The label of an object, state or motion: present, text, and not blank (FOON text has
  /// no way to write a blank one).
  std::optional<std::string> label_at(const json& object, const char* key, const std::string& pointer);

  /// A label or comment becomes one field of a FOON text line.
  bool is_text(std::string_view value, const std::string& pointer, bool comment = false);

  std::vector<std::string> strings_at(const json& object, const char* key, const std::string& pointer,
                                      bool comments = false);

  std::optional<long> id_at(const json& object, const char* key, const std::string& pointer);

  /// A list of ingredients, without the empty ones ("{salt,,pepper}" in FOON text, "" in
  /// FGA's JSON), each a warning: no label is empty.
  std::vector<std::string> ingredients_at(const json& object, const std::string& pointer);

  /// A true-or-false key of this toolchain's own; false when absent.
  bool flag_at(const json& object, const char* key, const std::string& pointer);

  /// Ingredients given per object belong to its "contains" state; without one, to its last
  /// state that relates to no object ("greased" {butter}); without that, to a new
  /// "contains" state. None: no state gets a list.
  static void attach_ingredients(ObjectNode& object, std::vector<std::string> ingredients);

  bool require_object(const json& value, const std::string& pointer, const char* what);

  // --- the lab's list shape -------------------------------------------------------------

  void read_lab_units(const json& units);

  std::optional<ObjectNode> read_lab_object(const json& value, const std::string& pointer);

  // --- this library's shape ---------------------------------------------------------------

  void read_document(const json& document);

  void read_unit(const json& entry, const std::string& pointer);

  /// A file that keeps no demonstrations (the lab's JSON, or this library's before it kept
  /// them) says what its store knows: the unit seen at its own times in the file's video.
  void seen_at_own_times(FunctionalUnit& unit);

  /// One a source, in order; with no "sources", the demonstrations' "at" and "video_id" say
  /// where each was written down.
  bool read_demonstrations(const json& list, const std::string& pointer, FunctionalUnit& unit);

  Provenance source_from_demonstration(const json& seen, const std::string& pointer);

  /// A demonstration's start or end: a time as written, or null.
  std::optional<std::string> time_at(const json& seen, const char* key, const std::string& pointer);

  /// What an object node and a motion node of FGA's JSON begin alike: a JSON object
  /// (`what` names it in the error), only the known keys, its line, its label (without
  /// one, nullopt) and its id.
  template <class Node>
  std::optional<Node> read_node_head(const json& value, const std::string& pointer, const char* what,
                                     std::initializer_list<const char*> known, const char* label_key,
                                     const char* id_key) {
    if (!require_object(value, pointer, what)) return std::nullopt;
    check_keys(value, pointer, known);
    Node node;
    node.line = locator_->find(pointer).line;
    const auto label = label_at(value, label_key, pointer);
    if (!label) return std::nullopt;
    node.label = *label;
    node.id = id_at(value, id_key, pointer);
    return node;
  }

  std::optional<ObjectNode> read_object(const json& value, const std::string& pointer);

  std::optional<MotionNode> read_motion(const json& value, const std::string& pointer);

  using ObjectReader = std::optional<ObjectNode> (JsonReader::*)(const json&, const std::string&);

  bool read_side(const json& entry, const char* key, const std::string& pointer, std::vector<ObjectNode>& side,
                 ObjectReader read_one);

  std::string_view text_;
  std::string file_;
  std::string video_;
  ReadResult result_;
  std::optional<JsonLocator> locator_;
  LimitedDiagnostics reported_{result_.diagnostics};
};

}  // namespace foon::detail
