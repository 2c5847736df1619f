#include "foon/merge/vocabulary_schema.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

namespace foon::merge {

namespace {

using Counts = std::map<std::string, std::size_t>;

/// Most used first, then by label, with how often each is used, and then any string. An
/// enum, not a list of consts: yaml-language-server offers an enum's values in every place,
/// a sequence's items among them (1.15 offers consts only as a mapping's values), and shows
/// enumDescriptions beside them.
nlohmann::ordered_json labels_definition(const Counts& counts, const std::string& what) {
  std::vector<std::pair<std::string, std::size_t>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  nlohmann::ordered_json labels = nlohmann::ordered_json::array(), uses = nlohmann::ordered_json::array();
  for (const auto& [label, count] : sorted) {
    labels.push_back(label);
    uses.push_back(what + ", used " + std::to_string(count) + (count == 1 ? " time" : " times"));
  }
  nlohmann::ordered_json known = {{"enum", std::move(labels)}, {"enumDescriptions", std::move(uses)}};
  // $comments, not descriptions: an editor shows the annotation schema's on hover.
  nlohmann::ordered_json any = {{"type", "string"}, {"$comment", "a label the FOON does not have yet"}};
  return {{"$comment", "a known " + what + " (" + std::to_string(counts.size()) + " in all), or a new one"},
          {"anyOf", nlohmann::ordered_json::array({std::move(known), std::move(any)})}};
}

/// The state words as editor snippets, most used first: yaml-language-server offers a
/// sequence item's enum in block style (`- ch|`), but in flow style (`[whole, ch|]`, as the
/// shipped files are written) it reads the word as a key of a map being begun and offers
/// only that map's keys and snippets; annotation.schema.json puts these snippets on the map
/// form of a state, so that the words come first there too, the relation keys after them.
/// Whether a word may be written alone in a flow list and read back as that string: no
/// flow indicator (`a, b`, brackets, braces), no `: ` or ` #` (a map, a comment), no
/// indicator or quote first, no blank at either end, and nothing YAML 1.2's core schema
/// reads as another type (true, Null, 12, 0x1f, .5, .inf). Others are left out of the
/// snippets (a label comes from files anyone may write); the enum still lists them.
bool plain_in_a_flow_list(const std::string& word) {
  if (word.empty() || word.front() == ' ' || word.back() == ' ' || word.back() == ':') return false;
  if (word.find_first_of(",[]{}\t\n\r") != std::string::npos) return false;
  if (word.find(": ") != std::string::npos || word.find(" #") != std::string::npos) return false;
  if (std::string("-?:!&*|>%@`'\"#").find(word.front()) != std::string::npos) return false;
  static const std::regex other_type(
      "true|True|TRUE|false|False|FALSE|null|Null|NULL|~|[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+|"
      "[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
  return !std::regex_match(word, other_type);
}

/// A snippet's text: `$`, `}` and `\` escaped, so that a word is inserted as it is.
std::string snippet_text(const std::string& word) {
  std::string text;
  for (const char c : word) {
    if (c == '$' || c == '}' || c == '\\') text += '\\';
    text += c;
  }
  return text;
}

nlohmann::ordered_json word_snippets(const Counts& words) {
  std::vector<std::pair<std::string, std::size_t>> sorted;
  for (const auto& [word, count] : words) {
    if (plain_in_a_flow_list(word)) sorted.emplace_back(word, count);
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  nlohmann::ordered_json snippets = nlohmann::ordered_json::array();
  for (const auto& [word, count] : sorted) {
    snippets.push_back({{"label", word},
                        {"description", "state, used " + std::to_string(count) + (count == 1 ? " time" : " times")},
                        {"bodyText", snippet_text(word)}});
  }
  return {{"$comment", "the state words, for an editor to offer in flow sequences (validates nothing)"},
          {"defaultSnippets", std::move(snippets)}};
}

}  // namespace

std::string vocabulary_schema(const Foon& foon, const std::string& source) {
  // A state is counted where it is a word alone ("chopped", "on" of a stove): "contains"
  // and "in" are keys of a map, and an editor offers them as keys.
  Counts objects, states, relations, relation_objects, motions;
  for (std::size_t i = 0; i < foon.unit_count(); ++i) {
    const FunctionalUnit unit = foon.unit(i);
    ++motions[unit.motion.label];
    for (const auto* nodes : {&unit.inputs, &unit.outputs}) {
      for (const auto& node : *nodes) {
        ++objects[node.label];
        for (const auto& state : node.states) {
          if (state.related_object) {
            ++relations[state.label];
            ++relation_objects[*state.related_object];
          } else if (!state.ingredients) {
            ++states[state.label];
          }
          if (state.ingredients) {
            for (const auto& ingredient : *state.ingredients) ++relation_objects[ingredient];
          }
        }
      }
    }
  }
  // A word also used as a relation ("on" of "on: plate") is left to the relation's key,
  // which an editor offers anyway: offered as a word too, the two would be merged into one
  // completion that writes neither.
  for (const auto& [relation, uses] : relations) states.erase(relation);
  // What goes into a relation or a list of ingredients is an object too.
  Counts any_object = objects;
  for (const auto& [label, uses] : relation_objects) any_object[label] += uses;
  nlohmann::ordered_json schema;
  schema["$schema"] = "http://json-schema.org/draft-07/schema#";
  schema["title"] = "FOON vocabulary";
  schema["description"] = "The labels of " + source +
                          ", generated by foon-merge --write-vocabulary-schema, for editors to complete labels in "
                          "annotations (annotation.schema.json refers to it). Any other label stays valid.";
  schema["definitions"] = {{"object", labels_definition(any_object, "object label")},
                           {"relation_object", labels_definition(relation_objects, "related object or ingredient")},
                           {"state", labels_definition(states, "state")},
                           {"state_words", word_snippets(states)},
                           {"motion", labels_definition(motions, "motion")}};
  return schema.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::strict) + "\n";
}

}  // namespace foon::merge
