// One segment through the maps: its motion, objects, the states its verb implies, and
// what is left to complete.

#include "foon/annotation/segments/detail/draft_unit.h"

#include <algorithm>

#include "foon/annotation/segments/narration.h"
#include "foon/util/text_util.h"

namespace foon::annotate::detail {

namespace {

/// The class key an id stands for in the release's table ("" when not known).
std::string class_key(const ClassTables& tables, const std::string& release, const std::optional<long>& id) {
  if (!id || release.empty()) return {};
  const auto table = tables.find(release);
  if (table == tables.end() || *id < 0 || static_cast<std::size_t>(*id) >= table->second.size()) return {};
  return table->second[static_cast<std::size_t>(*id)];
}

/// "pieces of meat": the part is no object of its own; meat is.
void drop_parts(std::vector<SegmentNoun>& nouns, const NounsMap& map) {
  for (std::size_t i = 0; i + 1 < nouns.size();) {
    std::string word = nouns[i].word;
    if (word.size() > 1 && word.back() == 's' && !map.parts.count(word)) word.pop_back();
    if (nouns[i + 1].preposition == "of" && map.parts.count(word)) {
      nouns[i + 1].preposition = nouns[i].preposition;
      nouns.erase(nouns.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    ++i;
  }
}

DraftState plain(const std::string& word) {
  return DraftState{word, {}, {}};
}

}  // namespace

void note_unknown(std::vector<UnknownWord>& words, const std::string& word) {
  const auto found = std::find_if(words.begin(), words.end(), [&](const UnknownWord& w) { return w.word == word; });
  if (found != words.end()) {
    ++found->uses;
  } else {
    words.push_back({word, 1});
  }
}

std::optional<DraftUnit> draft_unit(const Segment& segment, const std::string& release, const SegmentMaps& maps,
                                    DraftsMade& made) {
  // The verb and nouns: the file's own (EPIC-KITCHENS), else the narration's.
  std::string verb = segment.verb;
  std::vector<SegmentNoun> nouns = segment.nouns;
  const auto known = [&](const std::string& word) { return knows_verb(maps.verbs, word); };
  if (verb.empty() || nouns.empty()) {
    NarrationWords words = parse_narration(segment.narration, known);
    if (verb.empty()) verb = words.verb;
    if (nouns.empty()) nouns = std::move(words.nouns);
  } else {
    attach_prepositions(segment.narration, nouns);
  }
  drop_parts(nouns, maps.nouns);
  const VerbChoice choice = choose_verb(maps.verbs, verb, class_key(maps.verbs.classes, release, segment.verb_class));
  if (choice.kind == VerbChoice::Kind::skipped) {
    ++made.skipped[choice.key];
    ++made.skipped_total;
    return std::nullopt;
  }
  if (nouns.empty()) {
    ++made.without_objects;
    return std::nullopt;
  }
  DraftUnit unit;
  unit.start = segment.start;
  unit.end = segment.end;
  unit.start_s = segment.start_s;
  unit.note = segment.narration;
  unit.order = segment.order;

  std::vector<NounChoice> objects;
  bool unknown_noun = false;
  for (const auto& noun : nouns) {
    objects.push_back(choose_noun(maps.nouns, noun.word, class_key(maps.nouns.classes, release, noun.class_id)));
    if (!objects.back().known) {
      unknown_noun = true;
      note_unknown(made.unknown_nouns, noun.word);
    }
  }
  // What holds the first object afterwards (put it into the pan), and where it was taken from.
  std::optional<std::size_t> container, source;
  for (std::size_t i = 1; i < nouns.size(); ++i) {
    if (!container && is_container_preposition(nouns[i].preposition)) container = i;
    if (!source && (nouns[i].preposition == "from" || nouns[i].preposition == "out of")) source = i;
  }
  VerbRule rule;
  if (choice.kind == VerbChoice::Kind::rule) {
    rule = apply_classes(choice.rule, objects.front().entry.kind, container ? objects[*container].entry.kind : "");
    unit.motion = rule.motion.value_or(verb);
  } else {
    unit.motion = verb;
    note_unknown(made.unknown_verbs, verb);
    unit.todo.emplace_back("motion");
  }
  if (unknown_noun) unit.todo.emplace_back("objects");

  const std::string& main = objects.front().entry.label;
  const bool into = rule.into.value_or(false);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    DraftObject input{objects[i].entry.label, i == 0, {}};
    DraftObject output = input;
    if (i == 0) {
      for (const auto& state : rule.before.value_or(std::vector<std::string>{})) input.states.push_back(plain(state));
      if (source) input.states.push_back(DraftState{"in", objects[*source].entry.label, {}});
      for (const auto& state : rule.after.value_or(std::vector<std::string>{})) output.states.push_back(plain(state));
      if (into && container) {
        output.states.push_back(
            DraftState{relation_of(nouns[*container].preposition), objects[*container].entry.label, {}});
      }
    }
    if (into && container && i == *container) output.states.push_back(DraftState{"contains", {}, {main}});
    unit.inputs.push_back(std::move(input));
    unit.outputs.push_back(std::move(output));
  }
  // The tool the motion moves (the knife that cuts), named or not: it is the one in motion.
  if (rule.tool) {
    const auto named = std::find_if(unit.inputs.begin(), unit.inputs.end(),
                                    [&](const DraftObject& object) { return object.label == *rule.tool; });
    if (named == unit.inputs.end()) {
      unit.inputs.push_back({*rule.tool, true, {}});
      unit.outputs.push_back({*rule.tool, true, {}});
    }
    for (auto* side : {&unit.inputs, &unit.outputs}) {
      for (auto& object : *side) object.in_motion = object.label == *rule.tool;
    }
  }
  const bool has_before = rule.before.has_value() && !rule.before->empty();
  const bool has_after = rule.after.has_value() && !rule.after->empty();
  if (!has_before && !source) unit.todo.emplace_back("input states");
  if (!has_after && !(into && container)) unit.todo.emplace_back("output states");
  if (into && !container) unit.todo.emplace_back("container");
  return unit;
}

}  // namespace foon::annotate::detail
