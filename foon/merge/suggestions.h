#pragma once
/// The draft reconciliation file of --suggest-labels: the labels judged probably one
/// (foon/merge/label_judgement.h), as the maps of a --labels file, each group of labels
/// commented with its evidence, for a person to review before adopting it.

#include <string>
#include <vector>

#include "foon/merge/likely_duplicates.h"

namespace foon::merge {

/// One mapping of the draft: variant → canonical, per kind.
struct Suggestion {
  LabelKind kind;
  std::string variant, canonical;
};

/// The mappings the pairs make: labels joined by pairs form a group, and every label of a
/// group maps to its canonical label, the most used label that is not a misspelling (rules
/// are applied once, not chained, so "spring onion" maps straight to "scallion" even when
/// judged beside "green onion"). In order: by kind, then by variant.
std::vector<Suggestion> suggestions_of(const std::vector<LabelCensus::Pair>& pairs);

/// The file: a header saying how it was made (files: how many inputs; by_meaning: WordNet
/// was used), then the maps objects, states and motions, each group preceded by comments
/// with every pair of it (reason, evidence) and every label's uses and first place.
std::string suggestion_file(const std::vector<LabelCensus::Pair>& pairs, std::size_t files, bool by_meaning);

}  // namespace foon::merge
