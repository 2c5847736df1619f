#include "foon/present/annotation_outputs.h"

#include <filesystem>
#include <map>

#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/formats/writers.h"
#include "foon/present/graphviz.h"
#include "foon/present/review_page.h"
#include "foon/util/file_bytes.h"

namespace foon::annotate {
namespace {

/// The video ids of one -d run, each with the file that has it: each video's file is
/// named by its id, so two annotations of one id would write one file; the run then
/// writes nothing (which of the two is the video's is for a person).
struct VideoIds {
  std::map<std::string, std::string> places;  ///< id -> "FILE:LINE:COL" (or FILE) of its first annotation

  /// Takes the id for the file; an error (and false) when an earlier file has it.
  bool claim(const std::string& id, const Annotation* annotation, const std::string& shown, AnnotateRun& run,
             const DiagnosticSink& say) {
    const std::string place = annotation && annotation->video_id_line > 0
                                  ? shown + ":" + std::to_string(annotation->video_id_line) + ":" +
                                        std::to_string(annotation->video_id_column)
                                  : shown;
    const auto [first, added] = places.emplace(id, place);
    if (added) return true;
    say({place, 0, 0, Severity::error,
         "the video id '" + id + "' is also that of " + first->second +
             ", and -d names each video's file by its id; nothing is written (give each video its own id)"});
    run.clashed = true;
    return false;
  }
};

/// The folder a path is in ("." for a bare name), as the pages' links to videos need it.
std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

/// One file as read: its name in diagnostics, its text and what was made of it.
struct ReadFile {
  const std::string& file;
  std::string shown;
  std::string_view text;
  const AnnotationResult& result;
};

/// --format html: the file's review page, and its line on the index page of a folder.
void add_review_page(const AnnotateRequest& request, const ReadFile& read, VideoIds& ids,
                     std::vector<ReviewEntry>& reviewed, AnnotateRun& run, const DiagnosticSink& say) {
  const auto& annotation = read.result.annotation;
  // A video named by a relative path is relative to the annotation, wherever the page goes.
  ReviewPageOptions options;
  const std::string page_folder =
      !request.folder.empty() ? request.folder : (request.output == "-" ? "." : folder_of(request.output));
  options.media_base = media_base_between(page_folder, read.file == "-" ? "." : folder_of(read.file));
  const ReviewedFile as_read{read.shown, std::string(read.text), annotation, read.result.diagnostics};
  const std::string page = review_page(as_read, draw_svg, options);
  const std::string id = annotation ? annotation->video_id : video_id_of(read.file);
  if (!request.folder.empty() && id == "index") {
    say({read.shown, 0, 0, Severity::error, "a video id 'index' would name the index page; rename it"});
    run.any_invalid = true;
    return;
  }
  if (!request.folder.empty() && !ids.claim(id, annotation ? &*annotation : nullptr, read.shown, run, say)) return;
  run.outputs.add(request.folder.empty() ? request.output : request.folder + "/" + id + ".html", page);
  ReviewEntry entry{id + ".html", id, 0, count_errors(read.result.diagnostics),
                    count_warnings(read.result.diagnostics)};
  if (annotation) {
    entry.units = annotation->units.size();
    if (!annotation->title.empty()) entry.title = annotation->title;
  }
  reviewed.push_back(std::move(entry));
  run.any_invalid = run.any_invalid || !annotation;
}

/// The file's subgraph (and its picture), when it converts: a draft only with --drafts.
void add_subgraph(const AnnotateRequest& request, const ReadFile& read, Vocabulary& vocabulary, VideoIds& ids,
                  AnnotateRun& run, const DiagnosticSink& say) {
  if (!read.result.annotation) {
    run.any_invalid = true;
    return;
  }
  const Annotation& annotation = *read.result.annotation;
  if (annotation.draft) {
    if (request.check_only) {
      if (!request.quiet) say({read.shown, 0, 0, Severity::note, draft_summary(annotation)});
      return;
    }
    if (!request.drafts) {
      say(*draft_refusal(annotation));
      run.any_invalid = true;
      return;
    }
  }
  if (request.check_only) return;
  if (!request.folder.empty() && !ids.claim(annotation.video_id, &annotation, read.shown, run, say)) return;
  const Foon subgraph = to_subgraph(annotation);
  // New labels' ids, which the run then tells of: only the lab's text and JSON write ids.
  if (request.format == Format::lab || request.format == Format::json) assign_ids(subgraph, request.format, vocabulary);
  WriteOptions options;
  options.vocabulary = &vocabulary;
  const std::string written = write_foon(subgraph, request.format, options);
  const std::string path = request.folder.empty()
                               ? request.output
                               : request.folder + "/" + annotation.video_id + format_info(request.format).extension;
  run.outputs.add(path, written);
  // --render: the picture, one more output of the run (replaced with the others or not at all).
  if (!request.render.empty()) run.outputs.add(picture_path(path, request.render), draw(written, request.render));
}

}  // namespace

AnnotateRun annotate_files(const AnnotateRequest& request, LabelSources& labels, Vocabulary& vocabulary,
                           const DiagnosticSink& say) {
  AnnotateRun run;
  VideoIds ids;
  std::vector<ReviewEntry> reviewed;  // --format html -d: the index page's lines
  for (const auto& file : request.files) {
    const std::string shown = file == "-" ? "<stdin>" : file;
    std::string error;
    const auto text = FileBytes::open(file, error, FileBytes::most_small);
    if (!text) {
      say({shown, 0, 0, Severity::error, error});
      run.any_invalid = true;
      continue;
    }
    std::vector<Diagnostic> corpus_problems;
    const auto& known_labels = labels.of(file, corpus_problems);
    for (const auto& d : corpus_problems) say(d);
    const auto result = read_annotation(text->view(), shown, known_labels);
    for (const auto& d : result.diagnostics) {
      if (!request.quiet || d.severity == Severity::error) say(d);
    }
    const ReadFile read{file, shown, text->view(), result};
    if (request.html && !request.check_only) {
      add_review_page(request, read, ids, reviewed, run, say);
    } else {
      add_subgraph(request, read, vocabulary, ids, run, say);
    }
  }
  if (request.html && !request.folder.empty() && !reviewed.empty()) {
    run.outputs.add(request.folder + "/index.html", review_index(reviewed));
  }
  return run;
}

std::vector<Diagnostic> new_id_notes(const Vocabulary& known, const Vocabulary& now) {
  std::vector<Diagnostic> notes;
  for (const auto kind : {VocabularyKind::object, VocabularyKind::state, VocabularyKind::motion}) {
    for (const auto& entry : now.entries(kind)) {
      if (!known.id_of(kind, entry.label)) {
        notes.push_back(
            {"", 0, 0, Severity::note,
             "new " + vocabulary_kind_name(kind) + " id " + std::to_string(entry.id) + " for '" + entry.label + "'"});
      }
    }
  }
  return notes;
}

}  // namespace foon::annotate
