#pragma once
/// What a FOON label means, as far as WordNet tells: whether it is a word of its kind, its
/// base forms, and the one sense it most likely has in a kitchen. The merger's suggestions
/// and the retriever's substitutes and goal lookup all judge labels through these rules,
/// so that they agree.
///
/// The rules, and why (tuned on the lab's 111 revised subgraphs; docs/merging.md lists the
/// pairs they were judged on):
/// - An object label names a thing in a kitchen, so only noun senses whose topic fits a
///   kitchen count: food, plant, artifact, substance, animal, body, object, quantity,
///   shape. "scrapper" (a fighter) is no kitchen word, so it can be a misspelling of
///   "scraper"; "batter" is one, so it is not a misspelling of "butter".
/// - A state may be any word (an adjective, a participle, a noun: "leaf", "whole"); a
///   motion is a verb.
/// - An object label's senses are those of its topic: food when it has a food sense, else
///   artifact, else its first kitchen topic; its kitchen sense is the most frequent of them.
/// - Two object labels are synonyms when they share a sense of their topic and one of them
///   is only another name of that sense's head word ("cilantro" in "coriander, chinese
///   parsley, cilantro"), or one is the other's last word ("tin can", "can"). Not "cake"
///   and "patty" ("cake" heads a sense of its own, the baked one), not "bread" and "dough"
///   (they share only the slang sense "money"), and never a hypernym: a jalapeno is a
///   chili pepper, not the same thing.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/vocabulary_kind.h"
#include "foon/meaning/wordnet.h"

namespace foon {

/// True for the lexicographer files whose senses fit a kitchen ("noun.food", "noun.artifact"...).
bool is_kitchen_topic(std::string_view lexicographer_file);

/// Whether WordNet knows the label as a word of its kind (see above). A multi-word label
/// counts when WordNet has it whole ("frying pan").
bool is_word(std::string_view label, VocabularyKind kind);

/// The label's base forms in the parts of speech of its kind ("ribs" → "rib").
std::vector<std::string> base_forms(std::string_view label, VocabularyKind kind);

/// The inflection a label shows: "boiling" and "boiled" are different states though both
/// come from "boil", and so are "skin" and "skinned".
enum class Inflection { plain, progressive, past };
Inflection inflection_of(std::string_view label, VocabularyKind kind);

/// The object label's senses in its topic, most frequent first, and the first of them.
std::vector<Sense> kitchen_senses(std::string_view label);
std::optional<Sense> kitchen_sense(std::string_view label);

/// The sense that makes two object labels synonyms (see above), if any.
std::optional<Sense> synonym_sense(std::string_view a, std::string_view b);

}  // namespace foon
