// foon-annotate: YAML video annotations to FOON subgraphs, and existing subgraphs to YAML.
//
// The command line is parsed and checked first (nothing is opened); then the library does
// what it asks (foon/annotation, foon/present): each file read, validated and converted on
// its own, so that one bad annotation does not stop the others; its errors are caught
// once (run_tool).

#include <filesystem>
#include <iostream>

#include "annotator/options.h"
#include "cli/run_tool.h"
#include "foon/annotation/draft_list.h"
#include "foon/annotation/importer.h"
#include "foon/annotation/segments/draft_run.h"
#include "foon/annotation/skeleton.h"
#include "foon/present/annotation_outputs.h"
#include "foon/present/review_server.h"
#include "foon/present/review_site.h"
#include "foon/util/atomic_file.h"
#include "foon/util/installed_files.h"

namespace {

using foon::annotator::Arguments;
using foon::annotator::tool;

void say(const foon::Diagnostic& d) {
  std::cerr << foon::format_diagnostic(tool, d) << "\n";
}

/// Says the diagnostics (errors only when quiet); the exit code they make.
int said(const std::vector<foon::Diagnostic>& diagnostics, bool quiet) {
  for (const auto& d : diagnostics) {
    if (!quiet || d.severity == foon::Severity::error) say(d);
  }
  return foon::count_errors(diagnostics) > 0 ? foon::exit_code::bad_input : foon::exit_code::success;
}

int import_foon(const Arguments& arguments) {
  const foon::ReadResult read = foon::read_file(arguments.import_file);
  std::vector<foon::Diagnostic> diagnostics = read.diagnostics;
  const std::string yaml = foon::annotate::to_annotation_yaml(read.foon, foon::video_id_of(arguments.import_file),
                                                              arguments.import_file, diagnostics);
  for (const auto& d : diagnostics) say(d);
  if (foon::count_errors(read.diagnostics) > 0) return foon::exit_code::bad_input;
  foon::write_file_atomically(arguments.output.empty() ? "-" : arguments.output, yaml);
  return foon::exit_code::success;
}

int new_annotation(const Arguments& arguments) {
  const std::string& path = arguments.output.empty() ? std::string("-") : arguments.output;
  foon::annotate::NewVideo video = *arguments.new_video;
  const auto schema = foon::installed_file("schemas/annotation.schema.json");
  if (!arguments.schema_given && schema) video.schema = *schema;
  const std::string skeleton = foon::annotate::skeleton_annotation(video);
  if (path == "-") {
    foon::write_file_atomically(path, skeleton);
  } else if (!foon::write_new_file(path, skeleton)) {
    std::cerr << tool << ": error: " << path << ": the file exists; --new never replaces an annotation\n";
    return foon::exit_code::write_failed;
  }
  return foon::exit_code::success;
}

int drafts_from_segments(const Arguments& arguments) {
  foon::annotate::DraftRequest request;
  request.files = arguments.files;
  // The shipped maps: beside an installed foon-annotate, else the source tree's.
  std::string maps = FOON_SEGMENT_MAPS;
  if (const auto verbs = foon::installed_file("segments/verbs.yaml"))
    maps = std::filesystem::path(*verbs).parent_path();
  request.verbs = arguments.verbs.empty() ? foon::annotate::shipped_map(maps, "verbs.yaml") : arguments.verbs;
  request.nouns = arguments.nouns.empty() ? foon::annotate::shipped_map(maps, "nouns.yaml") : arguments.nouns;
  request.segments.source = arguments.source;
  if (const auto schema = foon::installed_file("schemas/annotation.schema.json")) request.options.schema = *schema;
  const auto result = foon::annotate::draft_from_segments(request);
  if (said(result.diagnostics, arguments.quiet) != foon::exit_code::success) return foon::exit_code::bad_input;
  if (!arguments.check_only) foon::annotate::write_drafts(result.made, arguments.folder);
  if (!arguments.quiet) {
    for (const auto& line : foon::annotate::drafts_report(result.made)) std::cerr << tool << ": note: " << line << "\n";
  }
  return foon::exit_code::success;
}

int list_drafts(const Arguments& arguments) {
  std::vector<foon::Diagnostic> diagnostics;
  for (const auto& draft : foon::annotate::drafts_among(arguments.files, diagnostics)) std::cout << draft << "\n";
  return said(diagnostics, arguments.quiet);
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
  if (said(setup, false) != foon::exit_code::success) return foon::exit_code::bad_input;
  setup.clear();
  const foon::Vocabulary known = vocabulary;
  // -q says errors only, and an unknown label is a warning: then no folder is read (make's
  // second run over each annotation, for its text subgraph, costs a file, not the corpus).
  foon::annotate::LabelSources labels =
      arguments.quiet && !arguments.serve && arguments.vocabulary.empty()
          ? foon::annotate::LabelSources::none()
          : foon::annotate::LabelSources(arguments.vocabulary, arguments.index_folder.empty() ? nullptr : &known,
                                         setup);
  said(setup, false);
  if (labels.failed()) return foon::exit_code::usage;
  if (arguments.serve) return serve(arguments, std::move(labels));

  foon::annotate::AnnotateRequest request{arguments.files,  arguments.output.empty() ? "-" : arguments.output,
                                          arguments.folder, arguments.format,
                                          arguments.html,   arguments.check_only,
                                          arguments.drafts, arguments.quiet,
                                          arguments.render};
  auto run = foon::annotate::annotate_files(request, labels, vocabulary, say);
  if (run.clashed) return foon::exit_code::bad_input;
  if (!run.outputs.empty() && !arguments.folder.empty()) foon::make_folders(arguments.folder);
  run.outputs.commit();
  // New labels got new ids: say which, so that the index can be updated.
  if (arguments.format == foon::Format::lab) said(foon::annotate::new_id_notes(known, vocabulary), false);
  return run.any_invalid ? foon::exit_code::bad_input : foon::exit_code::success;
}

}  // namespace

int main(int argc, char** argv) {
  return foon::tool_main<Arguments>(tool, argc, argv, foon::annotator::parse_arguments, run);
}
