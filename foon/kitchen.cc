#include "foon/kitchen.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foon/json_locator.h"
#include "foon/text_util.h"

namespace foon {

namespace {

bool read_whole(const std::string& path, std::string& content, std::vector<Diagnostic>& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.push_back({path, 0, 0, Severity::error, "cannot open the file"});
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  content = std::move(buffer).str();
  return true;
}

}  // namespace

std::vector<AssignmentObject> read_object_list(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::vector<AssignmentObject> objects;
  std::string text;
  if (!read_whole(path, text, diagnostics)) return objects;
  nlohmann::json list;
  try {
    list = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto at = position_of_offset(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string message = e.what();
    const auto colon = message.find(": ", message.find("column"));
    if (colon != std::string::npos) message = message.substr(colon + 2);
    diagnostics.push_back({path, at.line, at.column, Severity::error, "invalid JSON: " + message});
    return objects;
  }
  const JsonLocator locator(text);
  auto fail = [&](const std::string& pointer, const std::string& message) {
    const auto at = locator.find(pointer);
    diagnostics.push_back({path, at.line, at.column, Severity::error, message});
  };
  if (!list.is_array()) {
    fail("", "expected a list of objects, each {\"label\", \"states\", \"ingredients\", \"container\"}");
    return objects;
  }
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
    AssignmentObject object;
    object.label = to_lower(rtrim(item["label"].get<std::string>()));
    bool ok = true;
    auto strings = [&](const char* key, std::vector<std::string>& into, bool lower) {
      if (!item.contains(key)) return;
      const auto& values = item[key];
      if (!values.is_array() || !std::all_of(values.begin(), values.end(), [](const auto& v) { return v.is_string(); })) {
        fail(pointer + "/" + key, std::string("\"") + key + "\" must be a list of strings");
        ok = false;
        return;
      }
      for (const auto& value : values) into.push_back(lower ? to_lower(rtrim(value.get<std::string>())) : value.get<std::string>());
    };
    strings("states", object.states, true);
    strings("ingredients", object.ingredients, false);
    if (item.contains("container") && !item["container"].is_null()) {
      if (!item["container"].is_string()) {
        fail(pointer + "/container", "\"container\" must be a string or null");
        ok = false;
      } else {
        object.container = item["container"].get<std::string>();
      }
    }
    for (const auto& [key, value] : item.items()) {
      if (key != "label" && key != "states" && key != "ingredients" && key != "container") {
        fail(pointer + "/" + key, "unknown key \"" + key + "\"");
        ok = false;
      }
    }
    if (ok) objects.push_back(std::move(object));
  }
  return objects;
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
    rates[to_lower(rtrim(fields[0]))] = rate;
  }
  return rates;
}

std::set<std::string> read_utensils(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::set<std::string> utensils;
  std::string text;
  if (!read_whole(path, text, diagnostics)) return utensils;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!trim(line).empty()) utensils.insert(to_lower(rtrim(line)));
  }
  return utensils;
}

}  // namespace foon
