// foon-annotate: YAML video annotations to FOON subgraphs, and existing subgraphs to YAML.
//
// The command line is parsed and checked first (nothing is opened); then each file is
// read, validated and converted on its own, so that one bad annotation does not stop the
// others; library errors are caught once here.

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "annotator/options.h"
#include "cli/run_tool.h"
#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/annotation/importer.h"
#include "foon/annotation/segments/draft_run.h"
#include "foon/annotation/skeleton.h"
#include "foon/formats/formats.h"
#include "foon/formats/writers.h"
#include "foon/present/graphviz.h"
#include "foon/present/review_page.h"
#include "foon/present/review_server.h"
#include "foon/present/review_site.h"
#include "foon/util/atomic_file.h"
#include "foon/util/file_bytes.h"

namespace {

using foon::annotator::Arguments;
using foon::annotator::tool;

/// The video ids of one -d run, each with the file that has it.
struct VideoIds {
  std::map<std::string, std::string> places;  ///< id -> "FILE:LINE:COL" (or FILE) of its first annotation
  bool clashed = false;

  /// Takes the id for the file; false, reported, when an earlier file has it.
  bool claim(const std::string& id, const foon::annotate::Annotation* annotation, const std::string& shown) {
    const std::string place = annotation && annotation->video_id_line > 0
                                  ? shown + ":" + std::to_string(annotation->video_id_line) + ":" +
                                        std::to_string(annotation->video_id_column)
                                  : shown;
    const auto [first, added] = places.emplace(id, place);
    if (added) return true;
    std::cerr << tool << ": error: " << place << ": the video id '" << id << "' is also that of " << first->second
              << ", and -d names each video's file by its id; nothing is written (give each video its own "
                 "id)\n";
    clashed = true;
    return false;
  }
};

std::string extension(foon::Format format) {
  return foon::format_info(format).extension;
}

int import_foon(const Arguments& arguments) {
  const foon::ReadResult read = foon::read_file(arguments.import_file);
  std::vector<foon::Diagnostic> diagnostics = read.diagnostics;
  const std::string yaml = foon::annotate::to_annotation_yaml(read.foon, foon::video_id_of(arguments.import_file),
                                                              arguments.import_file, diagnostics);
  for (const auto& d : diagnostics) std::cerr << foon::format_diagnostic(tool, d) << "\n";
  if (foon::count_errors(read.diagnostics) > 0) return foon::exit_code::bad_input;
  foon::write_file_atomically(arguments.output.empty() ? "-" : arguments.output, yaml);
  return foon::exit_code::success;
}

/// The schema an installed foon-annotate ships beside it (PREFIX/bin/../share/foon/...),
/// if this one is installed.
std::optional<std::string> installed_schema() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  const auto schema = exe.parent_path().parent_path() / "share" / "foon" / "schemas" / "annotation.schema.json";
  if (!std::filesystem::is_regular_file(schema, error)) return std::nullopt;
  return schema.lexically_normal().string();
}

int new_annotation(const Arguments& arguments) {
  const std::string& path = arguments.output.empty() ? std::string("-") : arguments.output;
  foon::annotate::NewVideo video = *arguments.new_video;
  if (!arguments.schema_given) {
    if (const auto schema = installed_schema()) video.schema = *schema;
  }
  const std::string skeleton = foon::annotate::skeleton_annotation(video);
  if (path == "-") {
    foon::write_file_atomically(path, skeleton);
  } else if (!foon::write_new_file(path, skeleton)) {
    std::cerr << tool << ": error: " << path << ": the file exists; --new never replaces an annotation\n";
    return foon::exit_code::write_failed;
  }
  return foon::exit_code::success;
}

void print(const std::vector<foon::Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << foon::format_diagnostic(tool, d) << "\n";
}

/// The folder of the shipped segment maps: PREFIX/share/foon/segments beside an installed
/// foon-annotate, else the source tree's.
std::string shipped_maps_folder() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto folder = exe.parent_path().parent_path() / "share" / "foon" / "segments";
    if (std::filesystem::is_regular_file(folder / "verbs.yaml", error)) return folder.lexically_normal().string();
  }
  return FOON_SEGMENT_MAPS;
}

int drafts_from_segments(const Arguments& arguments) {
  foon::annotate::DraftRequest request;
  request.files = arguments.files;
  const std::string maps = shipped_maps_folder();
  request.verbs = arguments.verbs.empty() ? foon::annotate::shipped_map(maps, "verbs.yaml") : arguments.verbs;
  request.nouns = arguments.nouns.empty() ? foon::annotate::shipped_map(maps, "nouns.yaml") : arguments.nouns;
  request.segments.source = arguments.source;
  if (const auto schema = installed_schema()) request.options.schema = *schema;
  const auto result = foon::annotate::draft_from_segments(request);
  for (const auto& d : result.diagnostics) {
    if (!arguments.quiet || d.severity == foon::Severity::error) std::cerr << foon::format_diagnostic(tool, d) << "\n";
  }
  if (result.failed()) return foon::exit_code::bad_input;
  std::vector<std::pair<std::string, std::string>> drafts;
  for (const auto& draft : result.made.drafts)
    drafts.emplace_back(arguments.folder + "/" + draft.video + ".yaml", draft.text);
  if (!arguments.check_only && !drafts.empty()) {
    foon::make_folders(arguments.folder);
    if (const auto taken = foon::write_new_files(drafts)) {
      std::cerr << tool << ": error: " << *taken
                << ": the file exists; --segments never replaces an annotation, and wrote none of this run's drafts\n";
      return foon::exit_code::write_failed;
    }
  }
  if (!arguments.quiet) {
    for (const auto& line : foon::annotate::drafts_report(result.made)) std::cerr << tool << ": note: " << line << "\n";
  }
  return foon::exit_code::success;
}

/// --list-drafts: the annotations among FILE... (a folder's *.yaml, in name order) that
/// are drafts. Only files whose text holds "draft" are read whole. Only regular files are
/// read: make runs this while it reads its rules, and a FIFO named *.yaml would block it
/// (and every make after) forever; one in a folder is passed over with a warning.
int list_drafts(const Arguments& arguments) {
  std::vector<std::string> files;
  for (const auto& given : arguments.files) {
    std::error_code error;
    if (!std::filesystem::is_directory(given, error)) {
      files.push_back(given);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(given, error)) {
      if (entry.path().extension() == ".yaml") found.push_back(entry.path().string());
    }
    std::sort(found.begin(), found.end());
    for (const auto& file : found) {
      std::error_code type_error;
      const auto status = std::filesystem::status(file, type_error);
      // A broken symbolic link is read below, and its error said.
      if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) {
        files.push_back(file);
      } else if (!arguments.quiet) {
        std::cerr << tool << ": warning: " << file << ": "
                  << (std::filesystem::is_fifo(status)        ? "is a FIFO"
                      : std::filesystem::is_directory(status) ? "is a folder"
                      : std::filesystem::is_socket(status)    ? "is a socket"
                                                              : "is a device")
                  << ", not a regular file; passed over\n";
      }
    }
  }
  bool any_unreadable = false;
  for (const auto& file : files) {
    std::string error;
    const auto text = foon::FileBytes::open_regular(file, error, foon::FileBytes::most_small);
    if (!text) {
      std::cerr << tool << ": error: " << file << ": " << error << "\n";
      any_unreadable = true;
      continue;
    }
    if (text->view().find("draft") == std::string_view::npos) continue;
    const auto result = foon::annotate::read_annotation(text->view(), file);
    // An annotation too broken to read is no draft: converting it reports its errors.
    if (result.annotation && result.annotation->draft) std::cout << file << "\n";
  }
  return any_unreadable ? foon::exit_code::bad_input : foon::exit_code::success;
}

/// The folder a path is in ("." for a bare name), as the pages' links to videos need it.
std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

int serve(const Arguments& arguments, foon::annotate::LabelSources labels) {
  foon::annotate::ServeOptions options;
  options.files = foon::annotate::served_annotations(arguments.files);
  options.address = arguments.bind;
  options.port = arguments.port.value_or(0);
  options.labels = std::move(labels);
  return foon::annotate::serve_reviews(options, std::cout, std::cerr);
}

int run(const Arguments& arguments) {
  if (arguments.segments) return drafts_from_segments(arguments);
  if (arguments.list_drafts) return list_drafts(arguments);
  if (arguments.new_video) return new_annotation(arguments);
  if (!arguments.import_file.empty()) return import_foon(arguments);
  std::vector<foon::Diagnostic> setup;
  foon::Vocabulary vocabulary;
  if (!arguments.index_folder.empty()) vocabulary = foon::Vocabulary::read_folder(arguments.index_folder, setup);
  print(setup);
  if (foon::count_errors(setup) > 0) return foon::exit_code::bad_input;
  setup.clear();
  const foon::Vocabulary known = vocabulary;
  // -q says errors only, and an unknown label is a warning: then no folder is read (make's
  // second run over each annotation, for its text subgraph, costs a file, not the corpus).
  foon::annotate::LabelSources labels =
      arguments.quiet && !arguments.serve && arguments.vocabulary.empty()
          ? foon::annotate::LabelSources::none()
          : foon::annotate::LabelSources(arguments.vocabulary, arguments.index_folder.empty() ? nullptr : &known,
                                         setup);
  print(setup);
  if (labels.failed()) return foon::exit_code::usage;
  if (arguments.serve) return serve(arguments, std::move(labels));

  bool any_invalid = false;
  // -d: each video's file is named by its id, so two annotations of one id would write one
  // file; the run then writes nothing (which of the two is the video's is for a person).
  VideoIds video_ids;
  std::vector<foon::annotate::ReviewEntry> reviewed;  // --format html -d: the index page's lines
  // Every output of the run is replaced together once all are made, or none is.
  foon::OutputSet outputs;
  for (const auto& file : arguments.files) {
    const std::string shown = file == "-" ? "<stdin>" : file;
    std::string error;
    const auto text = foon::FileBytes::open(file, error, foon::FileBytes::most_small);
    if (!text) {
      std::cerr << tool << ": error: " << shown << ": " << error << "\n";
      any_invalid = true;
      continue;
    }
    std::vector<foon::Diagnostic> corpus_problems;
    const auto& known_labels = labels.of(file, corpus_problems);
    print(corpus_problems);
    const auto result = foon::annotate::read_annotation(text->view(), shown, known_labels);
    for (const auto& d : result.diagnostics) {
      if (!arguments.quiet || d.severity == foon::Severity::error)
        std::cerr << foon::format_diagnostic(tool, d) << "\n";
    }
    if (arguments.html && !arguments.check_only) {
      // A video named by a relative path is relative to the annotation, wherever the page goes.
      foon::annotate::ReviewPageOptions options;
      const std::string page_folder =
          !arguments.folder.empty()
              ? arguments.folder
              : (arguments.output.empty() || arguments.output == "-" ? "." : folder_of(arguments.output));
      options.media_base = foon::annotate::media_base_between(page_folder, file == "-" ? "." : folder_of(file));
      const foon::annotate::ReviewedFile as_read{shown, std::string(text->view()), result.annotation,
                                                 result.diagnostics};
      const std::string page = foon::annotate::review_page(as_read, foon::draw_svg, options);
      const std::string id = result.annotation ? result.annotation->video_id : foon::video_id_of(file);
      if (!arguments.folder.empty() && id == "index") {
        std::cerr << tool << ": error: " << shown << ": a video id 'index' would name the index page; rename it\n";
        any_invalid = true;
        continue;
      }
      if (!arguments.folder.empty() && !video_ids.claim(id, result.annotation ? &*result.annotation : nullptr, shown)) {
        continue;
      }
      outputs.add(arguments.folder.empty() ? (arguments.output.empty() ? "-" : arguments.output)
                                           : arguments.folder + "/" + id + ".html",
                  page);
      foon::annotate::ReviewEntry entry{id + ".html", id, 0, foon::count_errors(result.diagnostics),
                                        foon::count_warnings(result.diagnostics)};
      if (result.annotation) {
        entry.units = result.annotation->units.size();
        if (!result.annotation->title.empty()) entry.title = result.annotation->title;
      }
      reviewed.push_back(std::move(entry));
      any_invalid = any_invalid || !result.annotation;
      continue;
    }
    if (!result.annotation) {
      any_invalid = true;
      continue;
    }
    if (result.annotation->draft) {
      if (arguments.check_only) {
        if (!arguments.quiet) {
          std::cerr << tool << ": note: " << shown << ": " << foon::annotate::draft_summary(*result.annotation) << "\n";
        }
        continue;
      }
      if (!arguments.drafts) {
        std::cerr << foon::format_diagnostic(tool, *foon::annotate::draft_refusal(*result.annotation)) << "\n";
        any_invalid = true;
        continue;
      }
    }
    if (arguments.check_only) continue;
    if (!arguments.folder.empty() && !video_ids.claim(result.annotation->video_id, &*result.annotation, shown)) {
      continue;
    }
    const foon::Foon subgraph = foon::annotate::to_subgraph(*result.annotation);
    foon::WriteOptions options;
    options.vocabulary = &vocabulary;
    const std::string written = foon::write_foon(subgraph, arguments.format, options);
    std::string path = arguments.output.empty() ? "-" : arguments.output;
    if (!arguments.folder.empty())
      path = arguments.folder + "/" + result.annotation->video_id + extension(arguments.format);
    outputs.add(path, written);
    // --render: the picture, one more output of the run (replaced with the others or not at all).
    if (!arguments.render.empty())
      outputs.add(foon::picture_path(path, arguments.render), foon::draw(written, arguments.render));
  }
  if (video_ids.clashed) return foon::exit_code::bad_input;
  if (!outputs.empty() && !arguments.folder.empty()) foon::make_folders(arguments.folder);
  if (arguments.html && !arguments.folder.empty() && !reviewed.empty()) {
    outputs.add(arguments.folder + "/index.html", foon::annotate::review_index(reviewed));
  }
  outputs.commit();
  if (arguments.format == foon::Format::lab) {
    // New labels got new ids: say which, so that the index can be updated.
    for (const auto kind : {foon::VocabularyKind::object, foon::VocabularyKind::state, foon::VocabularyKind::motion}) {
      for (const auto& entry : vocabulary.entries(kind)) {
        if (!known.id_of(kind, entry.label)) {
          std::cerr << tool << ": note: new " << foon::vocabulary_kind_name(kind) << " id " << entry.id << " for '"
                    << entry.label << "'\n";
        }
      }
    }
  }
  return any_invalid ? foon::exit_code::bad_input : foon::exit_code::success;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, foon::annotator::parse_arguments, run);
}
