#pragma once
/// Draft annotations from segments (foon-annotate --segments): one draft a video, in the
/// YAML annotators write, one unit a segment in time order, at its times as written, its
/// narration kept as the unit's note. The verbs map gives each unit's motion and the
/// states its verb implies, the nouns map its objects; what a segment cannot say is marked
/// to complete (draft_marks.h).

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "foon/annotation/segments/segment.h"
#include "foon/annotation/segments/segment_maps.h"

namespace foon::annotate {

struct SegmentMaps {
  VerbsMap verbs;
  NounsMap nouns;
};

struct DraftOptions {
  /// The schema the modeline names, relative to the draft (or absolute).
  std::string schema = "../schemas/annotation.schema.json";
};

struct Draft {
  std::string video;  ///< its id: the draft is DIR/<video>.yaml
  std::string text;   ///< the annotation
  std::size_t units = 0;
  std::size_t to_complete = 0;  ///< units with a todo
};

/// A word a map lacks, kept as written, and how often it came.
struct UnknownWord {
  std::string word;
  std::size_t uses = 0;
};

struct DraftsMade {
  std::vector<Draft> drafts;  ///< by video id
  std::size_t segments = 0;   ///< read
  std::size_t units = 0;      ///< written: the segments less the skipped
  /// Segments the verbs map skips (a FOON does not want them), by the verb they were skipped as.
  std::map<std::string, std::size_t> skipped;
  std::size_t skipped_total = 0;
  /// Segments that name no object, which no unit can be made of.
  std::size_t without_objects = 0;
  std::vector<UnknownWord> unknown_verbs, unknown_nouns;  ///< in the order first seen
  std::vector<std::string> videos_all_skipped;            ///< no draft: every segment was skipped
};

/// A segments file and the name it was read as.
struct SegmentsFile {
  std::string name;
  const SegmentsRead* read = nullptr;
};

/// The drafts of every video of the files (a video in several files is one draft).
DraftsMade make_drafts(const std::vector<SegmentsFile>& files, const SegmentMaps& maps,
                       const DraftOptions& options = {});

/// What a run made, as the lines foon-annotate prints after it: the drafts, the segments
/// skipped, and each word a map lacks, once.
std::vector<std::string> drafts_report(const DraftsMade& made);

}  // namespace foon::annotate
