#pragma once
/// A draft's unit before it is written: what one segment becomes through the maps.

#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/segments/drafts.h"

namespace foon::annotate::detail {

/// A state of a draft's object: a word, a relation to an object, or what it contains.
struct DraftState {
  std::string word;                   ///< "sliced", or the relation ("in", "on"), or "contains"
  std::string object;                 ///< a relation's object
  std::vector<std::string> contents;  ///< what "contains" holds
};

struct DraftObject {
  std::string label;
  bool in_motion = false;
  std::vector<DraftState> states;
};

struct DraftUnit {
  std::string motion;
  std::string start, end;
  double start_s = 0;
  std::string note;
  std::vector<std::string> todo;
  std::vector<DraftObject> inputs, outputs;
  std::size_t file = 0, order = 0;  ///< where the segment was, to keep the files' order among equal times
};

/// What a segment becomes, or nullopt when the verbs map skips it or it names no object
/// (counted in made). RELEASE: the segment's file's (its class ids are of it).
std::optional<DraftUnit> draft_unit(const Segment& segment, const std::string& release, const SegmentMaps& maps,
                                    DraftsMade& made);

/// The unknown words, noted as they come.
void note_unknown(std::vector<UnknownWord>& words, const std::string& word);

}  // namespace foon::annotate::detail
