#pragma once
/// The reader of each segments format; read_segments (segment.h) picks one by the file's
/// header or shape.

#include <string>
#include <string_view>

#include "foon/annotation/segments/segment.h"

namespace foon::annotate {

/// EPIC-KITCHENS' CSVs of either release: columns by name (video_id, start_timestamp,
/// stop_timestamp, narration, verb, verb_class, noun, noun_class, all_nouns,
/// all_noun_classes); the release by its row id column (narration_id: 100; uid: 55).
SegmentsRead read_epic_csv(std::string_view text, const std::string& file);

/// ELAN's tab-delimited text export: a row an annotation (tier and participant optional,
/// then its begin, end and duration in any of hh:mm:ss.ms, ss.msec and msec, then its
/// text); header lines optional; the video named by a media line ("#file:///...MP4 --
/// offset: 0") or by options.source.
SegmentsRead read_elan_text(std::string_view text, const std::string& file, const SegmentOptions& options);

/// A VIA 3 project (JSON): each temporal segment (metadata with z: [start, end] and no
/// xy) with its attribute text, of the file its view names.
SegmentsRead read_via_project(std::string_view text, const std::string& file);

/// Whether a line is ELAN's: tab-separated, with two times before its last field.
bool looks_like_elan_row(std::string_view line);

/// A number of seconds as a time text, exactly: 1500 milliseconds is "1.5".
std::string seconds_text_of_milliseconds(long long milliseconds);

}  // namespace foon::annotate
