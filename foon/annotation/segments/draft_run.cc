// A run of --segments: maps, files, drafts.

#include "foon/annotation/segments/draft_run.h"

#include "foon/util/atomic_file.h"
#include "foon/util/file_bytes.h"

namespace foon::annotate {

namespace {

/// A file's bytes, or an error diagnostic.
std::shared_ptr<const FileBytes> bytes_of(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::string error;
  auto bytes = FileBytes::open(path, error, FileBytes::most_small);
  if (!bytes) diagnostics.push_back({path == "-" ? "<stdin>" : path, 0, 0, Severity::error, error});
  return bytes;
}

}  // namespace

std::string shipped_map(const std::string& folder, const char* name) {
  return folder + "/" + name;
}

DraftRunResult draft_from_segments(const DraftRequest& request) {
  DraftRunResult result;
  SegmentMaps maps;
  if (const auto verbs = bytes_of(request.verbs, result.diagnostics)) {
    maps.verbs = read_verbs_map(verbs->view(), request.verbs, result.diagnostics);
  }
  if (const auto nouns = bytes_of(request.nouns, result.diagnostics)) {
    maps.nouns = read_nouns_map(nouns->view(), request.nouns, result.diagnostics);
  }
  std::vector<SegmentsRead> reads;
  reads.reserve(request.files.size());
  for (const auto& file : request.files) {
    const std::string shown = file == "-" ? "<stdin>" : file;
    const auto bytes = bytes_of(file, result.diagnostics);
    if (!bytes) continue;
    reads.push_back(read_segments(bytes->view(), shown, request.segments));
    result.diagnostics.insert(result.diagnostics.end(), reads.back().diagnostics.begin(),
                              reads.back().diagnostics.end());
    if (reads.back().not_segments > 0) {
      const std::size_t regions = reads.back().not_segments;
      result.diagnostics.push_back({shown, 0, 0, Severity::note,
                                    std::to_string(regions) + (regions == 1 ? " region" : " regions") +
                                        " of frames (xy) left out: only segments of time become units"});
    }
  }
  if (result.failed()) return result;
  std::vector<SegmentsFile> files;
  for (std::size_t i = 0; i < reads.size(); ++i) files.push_back({request.files[i], &reads[i]});
  result.made = make_drafts(files, maps, request.options);
  return result;
}

void write_drafts(const DraftsMade& made, const std::string& folder) {
  std::vector<std::pair<std::string, std::string>> drafts;
  for (const auto& draft : made.drafts) drafts.emplace_back(folder + "/" + draft.video + ".yaml", draft.text);
  if (drafts.empty()) return;
  make_folders(folder);
  if (const auto taken = write_new_files(drafts)) {
    throw WriteError(*taken +
                     ": the file exists; --segments never replaces an annotation, and wrote none of this run's drafts");
  }
}

}  // namespace foon::annotate
