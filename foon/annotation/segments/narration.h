#pragma once
/// The verb and nouns of a narration, the words an annotator wrote for a segment ("put
/// the carrot into the pan", "still cutting onion"), for the files that give no verb and
/// nouns of their own (ELAN, VIA), and the preposition before each noun for those that do
/// (EPIC-KITCHENS' all_nouns), which says what holds what ("into the pan").

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/annotation/segments/segment.h"

namespace foon::annotate {

struct NarrationWords {
  std::string verb;  ///< as EPIC-KITCHENS writes verbs: "put-down", "cut" (of "cutting")
  std::vector<SegmentNoun> nouns;
};

/// KNOWN says whether a word is a verb the verbs map knows: it picks the verb's form
/// ("dicing" is dice, "stirring" stir) and which particles join it ("put in" is put-in).
NarrationWords parse_narration(std::string_view narration, const std::function<bool(const std::string&)>& known);

/// Gives each noun (EPIC-KITCHENS' "board:cutting", in the narration's order) the
/// preposition before it in the narration: "pour oil into pan" gives pan "into".
void attach_prepositions(std::string_view narration, std::vector<SegmentNoun>& nouns);

/// The words that relate a noun to the first object: "in", "into", "inside", "on",
/// "onto", "on top of" (it goes in or on it).
bool is_container_preposition(std::string_view preposition);
/// "in" or "on": the relation a container preposition makes.
std::string relation_of(std::string_view preposition);

}  // namespace foon::annotate
