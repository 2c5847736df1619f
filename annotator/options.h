#pragma once
/// foon-annotate's command line: its option table (cli/command_line.h) and what it asks for.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/skeleton.h"
#include "foon/formats/formats.h"

namespace foon::annotator {

inline constexpr const char* tool = "foon-annotate";

struct Arguments {
  std::vector<std::string> files;
  std::string output, folder, index_folder, vocabulary, import_file, render;
  std::optional<foon::annotate::NewVideo> new_video;
  foon::Format format = foon::Format::idless;
  bool check_only = false;
  bool quiet = false;         ///< errors only
  bool segments = false;      ///< --segments: FILE... are segments, made into drafts in -d DIR
  bool drafts = false;        ///< --drafts: drafts are converted as they are
  bool list_drafts = false;   ///< --list-drafts: print which FILE... are drafts
  std::string verbs, nouns;   ///< --segments: the maps (default: the shipped ones)
  std::string source;         ///< --source without --new: the video of an ELAN export
  bool html = false;          ///< a review page instead of the subgraph
  bool schema_given = false;  ///< --new --schema: else the installed schema, when there is one
  bool serve = false;         ///< --serve: the review pages on a local HTTP server
  std::string bind = "127.0.0.1";
  std::optional<std::uint16_t> port;
  bool bind_given = false;
};

/// The command line, checked (nothing is opened); nullopt when it was answered already
/// (--help, --version). Throws UsageError.
std::optional<Arguments> parse_arguments(int argc, char** argv);

}  // namespace foon::annotator
