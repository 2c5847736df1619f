#pragma once
/// Whether two labels of one kind are probably one label written two ways, and why: the
/// judgement behind the merger's warnings and its suggested reconciliation file.
///
/// Whatever the database:
/// - normal form: the same text once both are in Unicode's normal form C ("café" with
///   U+00E9, and with e and a combining U+0301), one label typed two ways.
/// With WordNet (foon/meaning/label_meaning.h says which senses count):
/// - spacing: the same letters once blanks and hyphens are left out ("table spoon");
/// - inflection: a base form in common and the same inflection ("ribs" and "rib",
///   "sauted" and "sauteed"; not "boiling" and "boiled"); a bare state and a past
///   participle only when said of one object ("cube" and "cubed" butter; not "skin" of
///   an onion and "skinned" salmon);
/// - misspelling: one or two edits apart (two for labels of 10 letters or more, or when
///   the rarer is no word at all) and the rarer, or the word in which it differs, is no
///   word of its kind ("baking try", "choocolate"; not "batter" beside "butter");
/// - synonym (objects only): one kitchen sense ("cilantro", "coriander").
/// Without WordNet, labels are compared by spelling alone: a plural ending, blanks and
/// hyphens, or one or two edits when the rarer is used at most a quarter as often.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foon/formats/vocabulary.h"
#include "foon/util/text_util.h"

namespace foon::merge {

struct CountedLabel {
  const std::string& label;
  std::size_t uses = 0;
  /// For a state: the objects it is said of, sorted, or null when not known.
  const std::vector<std::string>* said_of = nullptr;
};

enum class SameBecause { spacing, inflection, misspelling, synonym, normal_form };
std::string same_because_name(SameBecause reason);  ///< "spacing", "inflection", ..., "normal form"

struct Judgement {
  SameBecause reason;
  std::string evidence;  ///< "'try' is not a kitchen noun in WordNet", "one kitchen sense in WordNet (...)"
  /// For a misspelling, which label is the misspelt one; otherwise the rarer is the variant.
  std::optional<bool> first_is_variant;
};

/// The judgement on two distinct labels of one kind; nullopt when they look different.
/// by_meaning: WordNet's database is there.
std::optional<Judgement> judge_labels(const CountedLabel& a, const CountedLabel& b, VocabularyKind kind,
                                      bool by_meaning);

/// The blank-free letters ("table spoon" → "tablespoon"): an index key for candidates.
std::string letters_only(const std::string& label);

/// Edits allowed between two labels whose shorter has this length, and the most any pair gets.
std::size_t allowed_edits(std::size_t length);
constexpr std::size_t most_edits = 2;
/// Labels shorter than this are too short to tell a typo from another word ("pan", "pot").
constexpr std::size_t shortest_compared = 4;

}  // namespace foon::merge
