#pragma once
/// The verbs map and the nouns map of foon-annotate --segments: plain YAML files shipped
/// with the project (segments/verbs.yaml, segments/nouns.yaml, whose comments say every
/// key), that users edit and pass (--verbs, --nouns). The verbs map says what a segment's
/// verb becomes (a motion, the states it implies, whether it puts its object into
/// another), by the word used and by its objects' classes; the nouns map what each noun's
/// FOON label and class are. Neither looks at the video or the time.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// One entry of the verbs map; an entry under words, nouns or containers keeps what it
/// does not say from the one it is under.
struct VerbRule {
  std::optional<std::string> motion;
  std::optional<std::vector<std::string>> before, after;  ///< the first object's states
  std::optional<bool> into;                               ///< it goes in (or on) its container
  std::optional<std::string> tool;                        ///< an object the motion always moves
  std::map<std::string, VerbRule> words, nouns, containers;
};

/// Each release's class keys, in the order of their ids (EPIC-KITCHENS' verb_class,
/// noun_class).
using ClassTables = std::map<std::string, std::vector<std::string>>;

struct VerbsMap {
  ClassTables classes;
  std::set<std::string> skip;                ///< verbs whose segments a FOON does not want
  std::map<std::string, std::string> words;  ///< a word of another verb: grab is take
  std::map<std::string, VerbRule> verbs;
};

struct NounEntry {
  std::string label;  ///< its FOON label: "cutting board"
  std::string kind;   ///< its class: "utensil", "seasoning"
};

struct NounsMap {
  ClassTables classes;
  std::set<std::string> parts;  ///< the heads that name a part: "piece:meat" is meat
  std::map<std::string, NounEntry> nouns;
  /// Each entry by its label and by the noun's words as they read ("olive oil" for
  /// oil:olive): a narration names nouns so.
  std::map<std::string, std::string> by_words;
};

/// Reads a map: every problem a diagnostic at its line and column, as the annotation
/// reader reports them.
VerbsMap read_verbs_map(std::string_view text, const std::string& file, std::vector<Diagnostic>& diagnostics);
NounsMap read_nouns_map(std::string_view text, const std::string& file, std::vector<Diagnostic>& diagnostics);

/// EPIC-KITCHENS' "board:cutting" as it reads: "cutting board" (the modifiers, then the
/// head; "lid:pepper:container" is "pepper container lid").
std::string noun_as_it_reads(std::string_view noun);

/// The motion a verb becomes: found (rule), skipped, or not in the map.
struct VerbChoice {
  enum class Kind { rule, skipped, unknown } kind = Kind::unknown;
  std::string key;  ///< the entry (or skip word) it was found as
  VerbRule rule;    ///< its entry, its word's entry applied (nouns and containers apply later)
};
/// WORD as used, CLASS_KEY its EPIC-KITCHENS class ("" when not known).
VerbChoice choose_verb(const VerbsMap& map, const std::string& word, const std::string& class_key);
/// Whether the map knows a word (a verb, a word of one, a skipped verb): for narrations.
bool knows_verb(const VerbsMap& map, const std::string& word);
/// The rule with the entry for its first object's class, then its container's, applied.
VerbRule apply_classes(const VerbRule& rule, const std::string& object_class, const std::string& container_class);

/// What a noun becomes: its label and class, and whether the map knew it.
struct NounChoice {
  NounEntry entry;
  bool known = false;
};
/// WORD as written (EPIC-KITCHENS' form or a narration's words), CLASS_KEY its class ("").
NounChoice choose_noun(const NounsMap& map, const std::string& word, const std::string& class_key);

}  // namespace foon::annotate
