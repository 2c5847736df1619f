#pragma once
/// The FOON file formats this library reads and writes, and reading any of them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/core/foon.h"
#include "foon/util/diagnostics.h"
#include "foon/util/progress.h"

namespace foon {

enum class Format {
  lab,         ///< text with ids: O<id>, S<id>, M<id>, flags, times (FOON_API's FOON-111)
  idless,      ///< text without ids, with flags and times (the revised lab subgraphs)
  assignment,  ///< text without ids, flags, times or '*' (the course's universal FOON.txt)
  json,        ///< this library's lossless JSON: {"functional_units": [...]}, with provenance
  json_lab,    ///< the lab's JSON list of units in the assignment's object model
  dot,         ///< Graphviz drawing (write only)
  pack,        ///< the binary pack file (pack.h): read in place, with its index
  clips,       ///< every demonstration of every unit as CSV (write only: writers.h's write_clips)
};

/// A format's name (for --format), the extension of its files, and whether an output's
/// extension picks it (.json picks json, not json-lab; .txt is the id-less text).
struct FormatInfo {
  Format format;
  const char* name;
  const char* extension;
  bool picked_by_extension;
};
/// Every format, the default (idless) first: the one table of formats.
const std::vector<FormatInfo>& formats();
const FormatInfo& format_info(Format format);
/// "lab", "idless", "assignment", "json", "json-lab", "dot", "pack", "clips".
std::optional<Format> parse_format(std::string_view name);
std::string format_name(Format format);
/// The format an output's name asks for by its extension: .json, .dot, .foonpack, else
/// the id-less text.
Format format_for_path(std::string_view path);

/// Whether a reader builds the FOON's index (foon.h) before it returns. A FOON read without
/// it is a whole store, which any number of threads may read too, but it cannot be
/// searched; a reader of many inputs that only copies their units (the merger) skips it.
enum class Indexing { build, skip };

/// What a reader read: with its index built unless Indexing::skip was asked.
struct ReadResult {
  Foon foon;
  Format format = Format::idless;  ///< the dialect detected
  std::vector<Diagnostic> diagnostics;
};

/// Reads FOON text in any dialect; the dialect is detected from the lines themselves.
/// Never throws on malformed content: every problem is a diagnostic and reading goes on.
/// PROGRESS, when given, is told now and then how many bytes are read and units made.
ReadResult read_text(std::string_view content, const std::string& file_name, ObjectModel model = ObjectModel::level3,
                     const ProgressReport& progress = {}, Indexing indexing = Indexing::build);

/// Reads either JSON shape. Never throws on malformed content.
ReadResult read_json(std::string_view content, const std::string& file_name, ObjectModel model = ObjectModel::level3,
                     Indexing indexing = Indexing::build);

/// Reads a file ("-" is standard input): a pack file by its magic bytes, else JSON or
/// text by its first character.
ReadResult read_file(const std::string& path, ObjectModel model = ObjectModel::level3,
                     const ProgressReport& progress = {}, Indexing indexing = Indexing::build);

/// The object model a FOON's own dialect compares objects in, which retrieval searches it
/// in: the course's (ObjectModel::assignment) for a FOON that holds nothing the course's
/// text lacks (no id, motion flag, marker, time, '*', actor or success rate: the course's
/// FOON.txt, the lab's JSON list of units), the lab's level 3 for any other (the lab's text,
/// with ids or without, and what is merged from it). Decided by what the FOON holds, so
/// that a pack or a JSON file is searched as the text it was made from would be.
ObjectModel own_object_model(const Foon& foon);

/// read_file, the FOON's objects in its own model (own_object_model), indexed once: a pack
/// whose index is in that model is used as it lies.
ReadResult read_file_in_own_model(const std::string& path, const ProgressReport& progress = {});

}  // namespace foon
