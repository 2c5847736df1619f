// Reads the two JSON shapes: this library's {"functional_units": [...]} (its units in
// json_document_reader.cc) and the lab's list of units in the assignment's object model;
// the checks of single values both use.

#include "foon/formats/detail/json_reader.h"

#include <tuple>

#include "foon/core/demonstration.h"
#include "foon/core/times.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon {
namespace detail {

ReadResult JsonReader::read() {
  json document;
  try {
    document = json::parse(text_);
  } catch (const json::parse_error& e) {
    result_.diagnostics.push_back(json_syntax_error(text_, file_, e.byte, e.what()));
    return std::move(result_);
  } catch (const json::exception& e) {  // a number too large, and the like
    result_.diagnostics.push_back(json_syntax_error(text_, file_, 0, e.what()));
    return std::move(result_);
  }
  locator_.emplace(text_);
  for (auto& duplicate : duplicate_key_errors(*locator_, file_)) {
    error_at({duplicate.line, duplicate.column}, std::move(duplicate.message));
  }
  if (document.is_array()) {
    result_.format = Format::json_lab;
    read_lab_units(document);
  } else if (document.is_object() && document.contains("functional_units")) {
    result_.format = Format::json;
    read_document(document);
  } else {
    error("", "expected a list of functional units or an object with \"functional_units\"");
  }
  return std::move(result_);
}

void JsonReader::report(const std::string& pointer, Severity severity, std::string message) {
  report_at(locator_ ? locator_->find(pointer) : TextPosition{}, severity, std::move(message));
}

void JsonReader::report_at(TextPosition position, Severity severity, std::string message) {
  reported_.add({file_, position.line, position.column, severity, std::move(message)});
}

void JsonReader::error_at(TextPosition position, std::string message) {
  report_at(position, Severity::error, std::move(message));
}

void JsonReader::check_keys(const json& object, const std::string& pointer, std::initializer_list<const char*> known) {
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) == known.end()) {
      std::string at = pointer;
      at += '/';
      at += key;
      report(at, Severity::warning, "unknown key \"" + key + "\" is ignored");
    }
  }
}

std::optional<std::string> JsonReader::string_at(const json& object, const char* key, const std::string& pointer,
                                                 bool required) {
  if (!object.contains(key) || object[key].is_null()) {
    if (required) error(pointer, std::string("missing \"") + key + "\"");
    return std::nullopt;
  }
  if (!object[key].is_string()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be a string");
    return std::nullopt;
  }
  std::string value = object[key].get<std::string>();
  if (!is_text(value, pointer + "/" + key)) return std::nullopt;
  return value;
}

std::optional<std::string> JsonReader::label_at(const json& object, const char* key, const std::string& pointer) {
  auto value = string_at(object, key, pointer, true);
  if (value && trim(*value).empty()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" is blank: every object, state and motion has a label");
    return std::nullopt;
  }
  return value;
}

bool JsonReader::is_text(std::string_view value, const std::string& pointer, bool comment) {
  const auto fault = field_fault(value, comment);
  if (fault) {
    error(pointer, "the string " + *fault);
    return false;
  }
  // A comment is a comment line of the text: written as it is, it must read as one.
  if (comment && (value.empty() || value.front() != '#')) {
    error(pointer, "a comment must start with '#' (it is a comment line of the FOON text)");
    return false;
  }
  return true;
}

std::vector<std::string> JsonReader::strings_at(const json& object, const char* key, const std::string& pointer,
                                                bool comments) {
  std::vector<std::string> values;
  if (!object.contains(key)) return values;
  const auto& list = object[key];
  if (!list.is_array()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be a list of strings");
    return values;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string()) {
      error(pointer + "/" + key + "/" + std::to_string(i), std::string("each of \"") + key + "\" must be a string");
      continue;
    }
    std::string value = list[i].get<std::string>();
    if (is_text(value, pointer + "/" + key + "/" + std::to_string(i), comments)) values.push_back(std::move(value));
  }
  return values;
}

std::optional<long> JsonReader::id_at(const json& object, const char* key, const std::string& pointer) {
  if (!object.contains(key) || object[key].is_null()) return std::nullopt;
  if (!object[key].is_number_integer()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be a whole number");
    return std::nullopt;
  }
  return object[key].get<long>();
}

std::vector<std::string> JsonReader::ingredients_at(const json& object, const std::string& pointer) {
  std::vector<std::string> kept;
  const auto list = strings_at(object, "ingredients", pointer);
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (trim(list[i]).empty()) {
      warn(pointer + "/ingredients/" + std::to_string(i), "empty ingredient is not kept");
    } else {
      kept.push_back(list[i]);
    }
  }
  return kept;
}

bool JsonReader::flag_at(const json& object, const char* key, const std::string& pointer) {
  if (!object.contains(key)) return false;
  if (object[key].is_boolean()) return object[key].get<bool>();
  error(pointer + "/" + key, std::string("\"") + key + "\" must be true or false");
  return false;
}

void JsonReader::attach_ingredients(ObjectNode& object, std::vector<std::string> ingredients) {
  if (ingredients.empty()) return;  // FGA writes [] for every object without any
  auto holder =
      std::find_if(object.states.begin(), object.states.end(), [](const State& s) { return s.label == "contains"; });
  if (holder == object.states.end()) {
    auto plain =
        std::find_if(object.states.rbegin(), object.states.rend(), [](const State& s) { return !s.related_object; });
    if (plain != object.states.rend()) holder = std::prev(plain.base());
  }
  if (holder != object.states.end()) {
    holder->ingredients = std::move(ingredients);
  } else {
    object.states.push_back(State{.label = "contains", .ingredients = std::move(ingredients)});
  }
}

bool JsonReader::require_object(const json& value, const std::string& pointer, const char* what) {
  if (value.is_object()) return true;
  error(pointer, std::string(what) + " must be a JSON object");
  return false;
}

void JsonReader::read_lab_units(const json& units) {
  for (std::size_t i = 0; i < units.size(); ++i) {
    const std::string pointer = "/" + std::to_string(i);
    if (!require_object(units[i], pointer, "a functional unit")) continue;
    const auto& entry = units[i];
    check_keys(entry, pointer, {"input_nodes", "motion_node", "output_nodes"});
    FunctionalUnit unit;
    unit.sources.push_back({file_, locator_->find(pointer).line, video_});  // no times: seen at none
    bool ok = read_side(entry, "input_nodes", pointer, unit.inputs, &JsonReader::read_lab_object);
    ok = read_side(entry, "output_nodes", pointer, unit.outputs, &JsonReader::read_lab_object) && ok;
    if (auto motion = label_at(entry, "motion_node", pointer)) {
      unit.motion.label = *motion;
      unit.motion.line = locator_->find(pointer + "/motion_node").line;
    } else {
      ok = false;
    }
    if (ok) result_.foon.add_unit(unit);
  }
}

std::optional<ObjectNode> JsonReader::read_lab_object(const json& value, const std::string& pointer) {
  if (!require_object(value, pointer, "an object node")) return std::nullopt;
  check_keys(value, pointer, {"label", "states", "ingredients", "container"});
  const auto label = label_at(value, "label", pointer);
  if (!label) return std::nullopt;
  AssignmentObject object{*label, strings_at(value, "states", pointer), strings_at(value, "ingredients", pointer),
                          string_at(value, "container", pointer, false)};
  for (std::size_t i = 0; i < object.states.size(); ++i) {
    if (!trim(object.states[i]).empty()) continue;
    error(pointer + "/states/" + std::to_string(i), "a state is blank: every state has a label");
    return std::nullopt;
  }
  ObjectNode node = from_assignment_object(object);
  node.line = locator_->find(pointer).line;
  for (auto& state : node.states) state.line = node.line;
  return node;
}

}  // namespace detail

ReadResult read_json(std::string_view content, const std::string& file_name, ObjectModel model, Indexing indexing) {
  ReadResult result = detail::JsonReader(content, file_name, model).read();
  if (indexing == Indexing::build) result.foon.build_index();
  return result;
}

}  // namespace foon
