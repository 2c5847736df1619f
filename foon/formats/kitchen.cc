#include "foon/formats/kitchen.h"

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "foon/formats/detail/json_locator.h"
#include "foon/formats/detail/plain_object_list.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/yaml_tree.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon {

std::string kitchen_spelling(std::string_view text) {
  return to_lower(rtrim(text));
}

AssignmentObject kitchen_spelled(AssignmentObject object) {
  object.label = kitchen_spelling(object.label);
  for (auto& state : object.states) state = kitchen_spelling(state);
  return object;
}

namespace {

bool read_whole(const std::string& path, std::string& content, std::vector<Diagnostic>& diagnostics) {
  std::string error;
  const auto bytes = FileBytes::open(path, error, FileBytes::most_small);
  if (!bytes) {
    diagnostics.push_back({path, 0, 0, Severity::error, error});
    return false;
  }
  content = std::string(bytes->view());
  return true;
}

/// A YAML document as JSON, with where each value stood (by JSON pointer). Scalars stay
/// text: YAML 1.1's booleans ("on", "off", "yes") are states here, not true and false.
nlohmann::json yaml_to_json(const YamlNode& node, const std::string& pointer,
                            std::map<std::string, TextPosition>& places, const std::string& path,
                            std::vector<Diagnostic>& diagnostics) {
  places[pointer] = {node.line, node.column};
  if (node.is_sequence()) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      list.push_back(yaml_to_json(node.items[i], pointer + "/" + std::to_string(i), places, path, diagnostics));
    }
    return list;
  }
  if (node.is_map()) {
    nlohmann::json map = nlohmann::json::object();
    for (const auto& [key_node, value] : node.pairs) {
      const std::string key = key_node.is_scalar() ? key_node.scalar : "";
      if (map.contains(key)) {  // the tree keeps both; one of them would be dropped unseen
        diagnostics.push_back({path, key_node.line, key_node.column, Severity::error,
                               "key '" + key + "' is written twice in one map; only one value can be kept"});
      }
      std::string at = pointer + "/";
      at += key;
      map[key] = yaml_to_json(value, at, places, path, diagnostics);
    }
    return map;
  }
  if (node.is_null()) return nullptr;
  return node.scalar;
}

}  // namespace

bool is_yaml(const std::string& path) {
  return path.size() > 5 && (path.ends_with(".yaml") || path.ends_with(".yml"));
}

namespace {

/// An entry's "states": words, and relations as an annotation writes them, one-key maps of
/// a state and its related object ({"covered": "aluminium foil"}) or its ingredients
/// ({"seasoned": ["salt"]}). Words and relation keys are spelled as kitchens spell them;
/// related objects and ingredients are kept as written, as "container" and "ingredients".
template <class Fail, class Fits>
void read_states(const nlohmann::json& item, const std::string& pointer, AssignmentObject& object, bool& ok, Fail& fail,
                 Fits& fits) {
  if (!item.contains("states")) return;
  const auto refuse = [&](const std::string& where, const std::string& message) {
    fail(where, message);
    ok = false;
  };
  const auto& states = item["states"];
  const std::string at = pointer + "/states";
  if (!states.is_array()) {
    refuse(at, "\"states\" must be a list of states: words, or one-key maps of a relation and its object");
    return;
  }
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto& state = states[k];
    const std::string here = at + "/" + std::to_string(k);
    if (state.is_string()) {
      const auto& word = state.get_ref<const std::string&>();
      if (fits(word, here)) object.states.push_back(kitchen_spelling(word));
      continue;
    }
    if (!state.is_object()) {
      refuse(here,
             "a state is a word, or a one-key map of a relation and its object ({\"covered\": \"aluminium foil\"})");
      continue;
    }
    if (state.size() != 1) {
      refuse(here, "a relation is a map of one key, not " + std::to_string(state.size()) +
                       ": write each relation as a state of its own");
      continue;
    }
    // The one member, by the object's own iterator: its key and value live in `state` (a
    // proxy of items() would be gone at the end of this line).
    const auto member = state.begin();
    const std::string& key = member.key();
    const auto& value = member.value();
    std::string value_at = here + "/";
    value_at += key;
    if (trim(key).empty()) {
      refuse(here, "a relation must be a word or words, not blank");
      continue;
    }
    if (!fits(key, here)) continue;
    State relation{.label = kitchen_spelling(key)};
    const std::string of = "the object of '" + relation.label + "'";
    if (value.is_string()) {
      if (trim(value.get<std::string>()).empty()) {
        refuse(value_at, of + " must be a word or words, not blank");
        continue;
      }
      if (!fits(value.get<std::string>(), value_at)) continue;
      relation.related_object = value.get<std::string>();
    } else if (value.is_array() &&
               std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_string(); })) {
      std::vector<std::string> ingredients;
      bool all_fit = true;
      for (std::size_t i = 0; i < value.size(); ++i) {
        all_fit = fits(value[i].get<std::string>(), value_at + "/" + std::to_string(i)) && all_fit;
        ingredients.push_back(value[i].get<std::string>());
      }
      if (!all_fit) continue;
      relation.ingredients = std::move(ingredients);
    } else {
      refuse(value_at, of + " must be a string (the related object) or a list of strings (its ingredients)");
      continue;
    }
    object.relations.push_back(std::move(relation));
  }
}

/// A kitchen's or a goals file's list (goals: an entry may say "any": true).
std::vector<ListedGoal> read_list(std::string_view text, const std::string& path, bool yaml, bool goals,
                                  std::vector<Diagnostic>& diagnostics) {
  // The plain case in one pass; anything else through the DOM, with every value's line.
  if (!yaml) {
    if (auto plain = detail::read_plain_object_list(text, goals)) return std::move(*plain);
  }
  std::vector<ListedGoal> objects;
  nlohmann::json list;
  std::map<std::string, TextPosition> yaml_places;
  std::optional<JsonLocator> json_places;
  if (yaml) {
    const auto parsed = parse_yaml(text);
    if (const auto* problem = std::get_if<YamlError>(&parsed)) {
      diagnostics.push_back({path, problem->line, problem->column, Severity::error, problem->sentence()});
      return objects;
    }
    const auto errors = count_errors(diagnostics);
    list = yaml_to_json(std::get<YamlNode>(parsed), "", yaml_places, path, diagnostics);
    if (count_errors(diagnostics) > errors) return objects;
  } else {
    try {
      list = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      diagnostics.push_back(json_syntax_error(text, path, e.byte, e.what()));
      return objects;
    } catch (const nlohmann::json::exception& e) {  // a number too large, and the like
      diagnostics.push_back(json_syntax_error(text, path, 0, e.what()));
      return objects;
    }
    json_places.emplace(text);
    const auto duplicates = duplicate_key_errors(*json_places, path);
    diagnostics.insert(diagnostics.end(), duplicates.begin(), duplicates.end());
    if (!duplicates.empty()) return objects;
  }
  LimitedDiagnostics reported(diagnostics);
  auto fail = [&](const std::string& pointer, const std::string& message) {
    TextPosition at;
    if (json_places) {
      at = json_places->find(pointer);
    } else if (const auto it = yaml_places.find(pointer); it != yaml_places.end()) {
      at = it->second;
    }
    reported.add({path, at.line, at.column, Severity::error, message});
  };
  if (!list.is_array()) {
    fail("", "expected a list of objects, each {\"label\", \"states\", \"ingredients\", \"container\"}");
    return objects;
  }
  objects.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string pointer = "/" + std::to_string(i);
    const auto& item = list[i];
    if (!item.is_object()) {
      fail(pointer, "an object must be {\"label\", \"states\", \"ingredients\", \"container\"}");
      continue;
    }
    if (!item.contains("label") || !item["label"].is_string()) {
      fail(pointer, "missing \"label\" (a string)");
      continue;
    }
    bool ok = true;
    // Escapes ("\t", JSON's "\u0007", YAML's "\x07") can bring what no label holds.
    auto fits = [&](const std::string& value, const std::string& at) {
      const auto fault = field_fault(value);
      if (fault) {
        fail(at, "the string " + *fault);
        ok = false;
      }
      return !fault;
    };
    AssignmentObject object;
    if (!fits(item["label"].get<std::string>(), pointer + "/label")) continue;
    object.label = kitchen_spelling(item["label"].get<std::string>());
    auto strings = [&](const char* key, std::vector<std::string>& into, bool lower) {
      if (!item.contains(key)) return;
      const auto& values = item[key];
      if (!values.is_array() ||
          !std::all_of(values.begin(), values.end(), [](const auto& v) { return v.is_string(); })) {
        fail(pointer + "/" + key, std::string("\"") + key + "\" must be a list of strings");
        ok = false;
        return;
      }
      for (std::size_t k = 0; k < values.size(); ++k) {
        const std::string value = values[k].get<std::string>();
        if (fits(value, pointer + "/" + key + "/" + std::to_string(k)))
          into.push_back(lower ? kitchen_spelling(value) : value);
      }
    };
    read_states(item, pointer, object, ok, fail, fits);
    strings("ingredients", object.ingredients, false);
    if (item.contains("container") && !item["container"].is_null()) {
      if (!item["container"].is_string()) {
        fail(pointer + "/container", "\"container\" must be a string or null");
        ok = false;
      } else if (fits(item["container"].get<std::string>(), pointer + "/container")) {
        object.container = item["container"].get<std::string>();
      }
    }
    bool any = false;
    if (goals && item.contains("any")) {
      // (YAML's scalars arrive as text, so that states such as "on" stay words.)
      const auto& value = item["any"];
      if (value.is_boolean()) {
        any = value.get<bool>();
      } else if (yaml && value.is_string() && (value == "true" || value == "false")) {
        any = value == "true";
      } else {
        fail(pointer + "/any", "\"any\" must be true or false");
        ok = false;
      }
    }
    for (const auto& [key, value] : item.items()) {
      if (key != "label" && key != "states" && key != "ingredients" && key != "container" && !(goals && key == "any")) {
        std::string message = "unknown key \"" + key + "\"";
        if (key == "any") message += " (a goals file's, not a kitchen's)";
        std::string at = pointer + "/";
        at += key;
        fail(at, message);
        ok = false;
      }
    }
    if (!ok) continue;
    TextPosition at;
    if (json_places) {
      at = json_places->find(pointer);
    } else if (const auto it = yaml_places.find(pointer); it != yaml_places.end()) {
      at = it->second;
    }
    objects.push_back({std::move(object), any, at.line, at.column});
  }
  return objects;
}

/// Only the objects of a list.
std::vector<AssignmentObject> objects_of(std::vector<ListedGoal> listed) {
  std::vector<AssignmentObject> objects;
  objects.reserve(listed.size());
  for (auto& entry : listed) objects.push_back(std::move(entry.object));
  return objects;
}

/// A kitchen's or a goals file's list, read from its file (YAML by its name).
std::vector<ListedGoal> read_list_file(const std::string& path, bool goals, std::vector<Diagnostic>& diagnostics) {
  std::string text;
  if (!read_whole(path, text, diagnostics)) return {};
  return read_list(text, path, is_yaml(path), goals, diagnostics);
}

}  // namespace

std::vector<AssignmentObject> read_object_list(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  return objects_of(read_list_file(path, false, diagnostics));
}

std::vector<AssignmentObject> read_object_list_text(std::string_view text, const std::string& path, bool yaml,
                                                    std::vector<Diagnostic>& diagnostics) {
  return objects_of(read_list(text, path, yaml, false, diagnostics));
}

std::vector<ListedGoal> read_goal_list(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  return read_list_file(path, true, diagnostics);
}

std::vector<ListedGoal> read_goal_list_text(std::string_view text, const std::string& path, bool yaml,
                                            std::vector<Diagnostic>& diagnostics) {
  return read_list(text, path, yaml, true, diagnostics);
}

std::map<std::string, double> read_motion_rates(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::map<std::string, double> rates;
  std::string text;
  if (!read_whole(path, text, diagnostics)) return rates;
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (auto fault = text_line_error(path, number, line)) {
      diagnostics.push_back(std::move(*fault));
      continue;
    }
    const auto fields = split(line, '\t');
    if (fields.size() < 2 || trim(fields[1]).empty()) {
      diagnostics.push_back({path, number, line.size() + 1, Severity::error,
                             "motion '" + fields[0] + "' has no success rate (expected 'motion<TAB>rate')"});
      continue;
    }
    char* end = nullptr;
    const std::string rate_text(trim(fields[1]));
    const double rate = std::strtod(rate_text.c_str(), &end);
    if (end == rate_text.c_str() || *end != '\0' || rate < 0 || rate > 1) {
      diagnostics.push_back({path, number, fields[0].size() + 2, Severity::error,
                             "the success rate must be a number from 0 to 1, not '" + fields[1] + "'"});
      continue;
    }
    rates[kitchen_spelling(fields[0])] = rate;
  }
  return rates;
}

std::set<std::string> read_utensils(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::set<std::string> utensils;
  std::string text;
  if (!read_whole(path, text, diagnostics)) return utensils;
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (auto fault = text_line_error(path, number, line)) {
      diagnostics.push_back(std::move(*fault));
    } else if (!trim(line).empty()) {
      utensils.insert(kitchen_spelling(line));
    }
  }
  return utensils;
}

}  // namespace foon
