// The verbs and nouns maps: read from YAML, and the choices they make.

#include "foon/annotation/segments/segment_maps.h"

#include "foon/annotation/yaml_values.h"
#include "foon/formats/yaml_tree.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

const std::vector<std::string> verbs_map_keys = {"classes", "skip", "words", "verbs"};
const std::vector<std::string> nouns_map_keys = {"classes", "parts", "nouns"};
const std::vector<std::string> rule_keys = {"motion", "before", "after", "into",
                                            "tool",   "words",  "nouns", "containers"};
const std::vector<std::string> noun_keys = {"label", "class"};

class MapReader : public YamlValues {
 public:
  using YamlValues::YamlValues;

  /// The document's top-level map, or null after reporting why not.
  const YamlNode* document(std::string_view text, const std::vector<std::string>& keys, const char* what) {
    auto parsed = parse_yaml(text);
    if (const auto* problem = std::get_if<YamlError>(&parsed)) {
      diagnostics().push_back({file(), problem->line, problem->column, Severity::error, problem->sentence()});
      return nullptr;
    }
    document_ = std::get<YamlNode>(std::move(parsed));
    if (!document_.is_map()) {
      error(document_, std::string("a ") + what + " is a map with the keys " + join(keys, ", "));
      return nullptr;
    }
    keys_ = check_keys(document_, keys, std::string("the ") + what);
    return &document_;
  }
  const YamlNode* key(const std::string& name) const {
    const auto found = keys_.find(name);
    return found == keys_.end() ? nullptr : &found->second;
  }

  std::vector<std::string> words(const YamlNode& node, const std::string& what) {
    std::vector<std::string> kept;
    if (!node.is_sequence()) {
      error(node, what + " must be a list of words, not " + describe_kind(node));
      return kept;
    }
    for (const auto& item : node.items) {
      if (auto word = text(item, "each of " + what)) kept.push_back(to_lower(*word));
    }
    return kept;
  }

  ClassTables classes(const YamlNode& node) {
    ClassTables tables;
    if (!node.is_map()) {
      error(node, "'classes' must map each release to its class keys in the order of their ids");
      return tables;
    }
    for (const auto& [release, keys] : node.pairs) {
      if (auto name = text(release, "a release")) tables[*name] = words(keys, "the classes of '" + *name + "'");
    }
    return tables;
  }

  VerbRule rule(const YamlNode& node, const std::string& what) {
    VerbRule rule;
    if (node.is_scalar()) {  // "take: pick-and-place": the motion alone
      rule.motion = text(node, what);
      return rule;
    }
    if (!node.is_map()) {
      error(node, what + " must be a motion, or a map of " + join(rule_keys, ", ") + ", not " + describe_kind(node));
      return rule;
    }
    const auto keys = check_keys(node, rule_keys, what);
    if (keys.count("motion")) rule.motion = text(keys.at("motion"), "'motion' of " + what);
    if (keys.count("before")) rule.before = states(keys.at("before"), "'before' of " + what);
    if (keys.count("after")) rule.after = states(keys.at("after"), "'after' of " + what);
    if (keys.count("into")) rule.into = flag(keys.at("into"), "'into' of " + what);
    if (keys.count("tool")) rule.tool = text(keys.at("tool"), "'tool' of " + what);
    for (const auto& [name, rules] : {std::pair{"words", &rule.words}, std::pair{"nouns", &rule.nouns},
                                      std::pair{"containers", &rule.containers}}) {
      if (keys.count(name)) *rules = rule_map(keys.at(name), std::string("'") + name + "' of " + what);
    }
    return rule;
  }

  std::map<std::string, VerbRule> rule_map(const YamlNode& node, const std::string& what) {
    std::map<std::string, VerbRule> rules;
    if (!node.is_map()) {
      error(node, what + " must be a map of entries, not " + describe_kind(node));
      return rules;
    }
    for (const auto& [key, value] : node.pairs) {
      const auto name = text(key, "a key of " + what);
      if (!name) continue;
      if (rules.count(to_lower(*name))) {
        error(key, "'" + *name + "' is written twice in " + what);
        continue;
      }
      rules[to_lower(*name)] = rule(value, "'" + *name + "'");
    }
    return rules;
  }

 private:
  std::vector<std::string> states(const YamlNode& node, const std::string& what) { return words(node, what); }

  YamlNode document_;
  std::map<std::string, YamlNode> keys_;
};

VerbRule overlay(VerbRule base, const VerbRule& more) {
  if (more.motion) base.motion = more.motion;
  if (more.before) base.before = more.before;
  if (more.after) base.after = more.after;
  if (more.into) base.into = more.into;
  if (more.tool) base.tool = more.tool;
  if (!more.words.empty()) base.words = more.words;
  if (!more.nouns.empty()) base.nouns = more.nouns;
  if (!more.containers.empty()) base.containers = more.containers;
  return base;
}

std::string head_of_verb(const std::string& word) {
  return word.substr(0, word.find('-'));
}

}  // namespace

std::string noun_as_it_reads(std::string_view noun) {
  const auto parts = split(noun, ':');
  std::string text;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].empty()) continue;
    text += (text.empty() ? "" : " ") + parts[i];
  }
  return text.empty() ? std::string(parts.front()) : text + (parts.front().empty() ? "" : " " + parts.front());
}

VerbsMap read_verbs_map(std::string_view text, const std::string& file, std::vector<Diagnostic>& diagnostics) {
  MapReader reader(file);
  VerbsMap map;
  if (reader.document(text, verbs_map_keys, "verbs map")) {
    if (const auto* node = reader.key("classes")) map.classes = reader.classes(*node);
    if (const auto* node = reader.key("skip")) {
      for (auto& word : reader.words(*node, "'skip'")) map.skip.insert(std::move(word));
    }
    if (const auto* node = reader.key("words")) {
      if (!node->is_map()) {
        reader.error(*node, "'words' must map each word to the verb it is (grab: take)");
      } else {
        for (const auto& [word, verb] : node->pairs) {
          const auto from = reader.text(word, "a word");
          const auto to = reader.text(verb, "the verb of a word");
          if (from && to) map.words[to_lower(*from)] = to_lower(*to);
        }
      }
    }
    if (const auto* node = reader.key("verbs")) map.verbs = reader.rule_map(*node, "'verbs'");
    for (const auto& [key, rule] : map.verbs) {
      if (!rule.motion) {
        reader.diagnostics().push_back(
            {file, 0, 0, Severity::error, "the verb '" + key + "' of the verbs map has no motion"});
      }
    }
  }
  diagnostics.insert(diagnostics.end(), reader.diagnostics().begin(), reader.diagnostics().end());
  return map;
}

NounsMap read_nouns_map(std::string_view text, const std::string& file, std::vector<Diagnostic>& diagnostics) {
  MapReader reader(file);
  NounsMap map;
  if (reader.document(text, nouns_map_keys, "nouns map")) {
    if (const auto* node = reader.key("classes")) map.classes = reader.classes(*node);
    if (const auto* node = reader.key("parts")) {
      for (auto& word : reader.words(*node, "'parts'")) map.parts.insert(std::move(word));
    }
    if (const auto* node = reader.key("nouns")) {
      if (!node->is_map()) {
        reader.error(*node, "'nouns' must map each noun to its label and class");
      } else {
        for (const auto& [key, value] : node->pairs) {
          const auto noun = reader.text(key, "a noun");
          if (!noun) continue;
          NounEntry entry;
          if (value.is_scalar()) {
            entry.label = value.scalar;
          } else if (value.is_map()) {
            const auto keys = reader.check_keys(value, noun_keys, "the noun '" + *noun + "'");
            if (keys.count("label")) entry.label = reader.text(keys.at("label"), "'label'").value_or("");
            if (keys.count("class")) entry.kind = reader.text(keys.at("class"), "'class'").value_or("");
          } else {
            reader.error(value,
                         "the noun '" + *noun + "' must be its label or {label, class}, not " + describe_kind(value));
            continue;
          }
          if (entry.label.empty()) entry.label = noun_as_it_reads(*noun);
          const std::string name = to_lower(*noun);
          if (map.nouns.count(name)) {
            reader.error(key, "the noun '" + *noun + "' is written twice");
            continue;
          }
          map.by_words.try_emplace(to_lower(entry.label), name);
          map.by_words.try_emplace(noun_as_it_reads(name), name);
          map.nouns.emplace(name, std::move(entry));
        }
      }
    }
  }
  diagnostics.insert(diagnostics.end(), reader.diagnostics().begin(), reader.diagnostics().end());
  return map;
}

VerbChoice choose_verb(const VerbsMap& map, const std::string& word, const std::string& class_key) {
  const std::string head = head_of_verb(word);
  const auto word_of = [&](const std::string& w) {
    const auto found = map.words.find(w);
    return found == map.words.end() ? std::string() : found->second;
  };
  VerbChoice choice;
  for (const std::string& key : {word, word_of(word), class_key, head, word_of(head)}) {
    if (key.empty()) continue;
    if (map.skip.count(key)) {
      choice.kind = VerbChoice::Kind::skipped;
      choice.key = key;
      return choice;
    }
    const auto found = map.verbs.find(key);
    if (found == map.verbs.end()) continue;
    choice.kind = VerbChoice::Kind::rule;
    choice.key = key;
    choice.rule = found->second;
    // The entry of the word used, within its verb's ("slice" of cut; slice-into is slice).
    for (const std::string& used : {word, head}) {
      const auto sub = found->second.words.find(used);
      if (sub != found->second.words.end()) {
        choice.rule = overlay(choice.rule, sub->second);
        break;
      }
    }
    choice.rule.words.clear();
    return choice;
  }
  return choice;
}

bool knows_verb(const VerbsMap& map, const std::string& word) {
  return map.verbs.count(word) || map.words.count(word) || map.skip.count(word);
}

VerbRule apply_classes(const VerbRule& rule, const std::string& object_class, const std::string& container_class) {
  VerbRule applied = rule;
  if (const auto found = rule.nouns.find(object_class); !object_class.empty() && found != rule.nouns.end()) {
    applied = overlay(applied, found->second);
  }
  if (const auto found = applied.containers.find(container_class);
      !container_class.empty() && found != applied.containers.end()) {
    applied = overlay(applied, found->second);
  }
  return applied;
}

NounChoice choose_noun(const NounsMap& map, const std::string& written, const std::string& class_key) {
  const std::string word = to_lower(written);
  const auto entry_of = [&](const std::string& key) -> const NounEntry* {
    if (const auto found = map.nouns.find(key); found != map.nouns.end()) return &found->second;
    if (const auto found = map.by_words.find(key); found != map.by_words.end()) return &map.nouns.at(found->second);
    return nullptr;
  };
  if (const NounEntry* entry = entry_of(word)) return {*entry, true};
  const bool epic_form = word.find(':') != std::string::npos;
  // EPIC-KITCHENS' head first ("piece:meat"), a narration's last ("meat piece").
  const auto parts = split(word, epic_form ? ':' : ' ');
  const std::string head = epic_form ? parts.front() : parts.back();
  if (epic_form && map.parts.count(head) && parts.size() > 1) {
    // "piece:meat" is meat.
    std::string rest;
    for (std::size_t i = 1; i < parts.size(); ++i) rest += (rest.empty() ? "" : ":") + parts[i];
    return choose_noun(map, rest, class_key);
  }
  if (!class_key.empty()) {
    if (const NounEntry* entry = entry_of(class_key)) return {{noun_as_it_reads(word), entry->kind}, true};
  }
  if (parts.size() > 1) {
    if (const NounEntry* entry = entry_of(head)) return {{noun_as_it_reads(word), entry->kind}, true};
  }
  return {{noun_as_it_reads(word), ""}, false};
}

}  // namespace foon::annotate
