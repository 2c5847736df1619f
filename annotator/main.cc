// foon-annotate: YAML video annotations to FOON subgraphs, and existing subgraphs to YAML.
//
// The command line is parsed and checked first (nothing is opened); then each file is
// read, validated and converted on its own, so that one bad annotation does not stop the
// others; library errors are caught once here.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "annotator/annotation.h"
#include "annotator/importer.h"
#include "annotator/review_page.h"
#include "annotator/skeleton.h"
#include "foon/atomic_file.h"
#include "foon/cli.h"
#include "foon/formats.h"
#include "foon/graphviz.h"
#include "foon/writers.h"

namespace {

constexpr const char* tool = "foon-annotate";

constexpr const char* usage_text =
    R"(Usage: foon-annotate FILE.yaml... [-o OUT | -d DIR] [--format F] [--index DIR] [--check]
       foon-annotate --import FILE [-o OUT.yaml]
       foon-annotate --new ID --source URL [--title T] [--schema PATH] [-o OUT.yaml]

Turns the YAML annotation of each cooking video into that video's FOON subgraph, after
validating it: every problem of every file is reported, as "FILE:LINE:COL: sentence".
"-" reads standard input.

Options:
  -o, --output OUT     write the subgraph to OUT (one input file only); default: stdout
  -d, --dir DIR        write DIR/<video id>.<txt|json|dot>, one file a video
  -f, --format F       idless (default; the revised lab subgraphs' dialect), lab (ids from
                       --index; new labels get new ids, reported), json, dot, or html: a
                       review page (the subgraph drawn by Graphviz's dot, each motion
                       linked to the video at its time, every problem marked on its node),
                       written for an invalid annotation too, its problems listed;
                       with -d, also DIR/index.html, the pages' index
      --index DIR      vocabulary index: labels not in it are warned about, with the
                       nearest known ones; lab output takes its ids from it
      --check          validate only; write nothing
      --render png|svg with --format dot and -o or -d: also draw each file with Graphviz's dot
      --import FILE    write FILE (any FOON dialect) as annotation YAML
      --new ID         write the skeleton of a new video's annotation (the editor's
                       modeline, the video block, one unit with every key), valid as it
                       stands; -o never replaces an existing file
      --source URL     --new: where the video is (a YouTube page, a video file)
      --title T        --new: the video's title
      --schema PATH    --new: the schema the modeline names (default:
                       ../schemas/annotation.schema.json, as from videos_annotations/)
  -h, --help           print this help and exit
      --version        print the version and exit

Exit status:
  0  written (warnings allowed)
  2  usage error
  3  an annotation is invalid: nothing is written for that file; the others are
  4  an output could not be written (--new: the file exists), and nothing was
)";

struct Arguments {
  std::vector<std::string> files;
  std::string output, folder, index_folder, import_file, render;
  std::optional<foon::annotate::NewVideo> new_video;
  foon::Format format = foon::Format::idless;
  bool check_only = false;
  bool html = false;  ///< a review page instead of the subgraph
};

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  std::vector<std::string> words(argv + 1, argv + argc);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= words.size()) throw foon::UsageError{"option " + word + " needs a value"};
      return words[++i];
    };
    if (word == "-" || word.empty() || word[0] != '-') {
      arguments.files.push_back(word);
    } else if (word == "-h" || word == "--help") {
      std::cout << usage_text;
      return std::nullopt;
    } else if (word == "--version") {
      std::cout << "foon-annotate 0.1.0\n";
      return std::nullopt;
    } else if (word == "-o" || word == "--output") {
      arguments.output = value();
    } else if (word == "-d" || word == "--dir") {
      arguments.folder = value();
    } else if (word == "-f" || word == "--format") {
      const std::string name = value();
      const auto format = foon::parse_format(name);
      if (name == "html") {
        arguments.html = true;
        continue;
      }
      if (!format || *format == foon::Format::assignment || *format == foon::Format::json_lab) {
        throw foon::UsageError{"unknown format '" + name + "'; expected idless, lab, json, dot or html"};
      }
      arguments.format = *format;
    } else if (word == "--index") {
      arguments.index_folder = value();
    } else if (word == "--check") {
      arguments.check_only = true;
    } else if (word == "--render") {
      arguments.render = value();
      if (arguments.render != "png" && arguments.render != "svg") throw foon::UsageError{"--render takes png or svg"};
    } else if (word == "--import") {
      arguments.import_file = value();
    } else if (word == "--new") {
      if (!arguments.new_video) arguments.new_video.emplace();
      arguments.new_video->id = value();
    } else if (word == "--source" || word == "--title" || word == "--schema") {
      if (!arguments.new_video) throw foon::UsageError{word + " goes with --new, which must come first"};
      std::string& field = word == "--source"  ? arguments.new_video->source
                           : word == "--title" ? arguments.new_video->title
                                               : arguments.new_video->schema;
      field = value();
    } else {
      throw foon::UsageError{"unknown option '" + word + "'"};
    }
  }
  if (arguments.new_video) {
    if (!arguments.files.empty() || !arguments.import_file.empty()) {
      throw foon::UsageError{"--new writes a new annotation and reads nothing"};
    }
    if (const auto problem = foon::annotate::new_video_problem(*arguments.new_video)) throw foon::UsageError{*problem};
    return arguments;
  }
  if (!arguments.import_file.empty()) {
    if (!arguments.files.empty()) throw foon::UsageError{"--import takes one FOON file and no annotations"};
    return arguments;
  }
  if (arguments.files.empty()) throw foon::UsageError{"no annotation FILE given"};
  if (!arguments.output.empty() && !arguments.folder.empty()) throw foon::UsageError{"give -o or -d, not both"};
  if (!arguments.output.empty() && arguments.files.size() > 1)
    throw foon::UsageError{"-o takes one input file; use -d DIR"};
  if (!arguments.render.empty() &&
      (arguments.format != foon::Format::dot || (arguments.folder.empty() && arguments.output.empty()))) {
    throw foon::UsageError{"--render needs --format dot and a file to draw from (-o FILE.dot or -d DIR)"};
  }
  return arguments;
}

std::string extension(foon::Format format) {
  if (format == foon::Format::json) return ".json";
  if (format == foon::Format::dot) return ".dot";
  return ".txt";
}

bool read_input(const std::string& path, std::string& text) {
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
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

int new_annotation(const Arguments& arguments) {
  const std::string& path = arguments.output.empty() ? std::string("-") : arguments.output;
  if (path != "-" && std::filesystem::exists(path)) {
    std::cerr << tool << ": error: " << path << ": the file exists; --new never replaces an annotation\n";
    return foon::exit_code::write_failed;
  }
  foon::write_file_atomically(path, foon::annotate::skeleton_annotation(*arguments.new_video));
  return foon::exit_code::success;
}

int run(const Arguments& arguments) {
  if (arguments.new_video) return new_annotation(arguments);
  if (!arguments.import_file.empty()) return import_foon(arguments);
  std::vector<foon::Diagnostic> setup;
  foon::Vocabulary vocabulary;
  if (!arguments.index_folder.empty()) vocabulary = foon::Vocabulary::read_folder(arguments.index_folder, setup);
  for (const auto& d : setup) std::cerr << foon::format_diagnostic(tool, d) << "\n";
  if (foon::count_errors(setup) > 0) return foon::exit_code::bad_input;
  const foon::Vocabulary known = vocabulary;

  bool any_invalid = false;
  std::vector<foon::annotate::ReviewEntry> reviewed;  // --format html -d: the index page's lines
  if (!arguments.folder.empty() && !arguments.check_only) foon::make_folders(arguments.folder);
  for (const auto& file : arguments.files) {
    const std::string shown = file == "-" ? "<stdin>" : file;
    std::string text;
    if (!read_input(file, text)) {
      std::cerr << tool << ": error: " << shown << ": cannot open the file\n";
      any_invalid = true;
      continue;
    }
    const auto result = foon::annotate::read_annotation(text, shown, vocabulary);
    for (const auto& d : result.diagnostics) std::cerr << foon::format_diagnostic(tool, d) << "\n";
    if (arguments.html && !arguments.check_only) {
      const std::string page =
          foon::annotate::review_page(result.annotation, result.diagnostics, shown, foon::draw_svg);
      const std::string id = result.annotation ? result.annotation->video_id : foon::video_id_of(file);
      if (!arguments.folder.empty() && id == "index") {
        std::cerr << tool << ": error: " << shown << ": a video id 'index' would name the index page; rename it\n";
        any_invalid = true;
        continue;
      }
      foon::write_file_atomically(arguments.folder.empty() ? (arguments.output.empty() ? "-" : arguments.output)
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
    if (arguments.check_only) continue;
    const foon::Foon subgraph = foon::annotate::to_subgraph(*result.annotation);
    foon::WriteOptions options;
    options.vocabulary = &vocabulary;
    const std::string written = foon::write_foon(subgraph, arguments.format, options);
    std::string path = arguments.output.empty() ? "-" : arguments.output;
    if (!arguments.folder.empty())
      path = arguments.folder + "/" + result.annotation->video_id + extension(arguments.format);
    foon::write_file_atomically(path, written);
    if (!arguments.render.empty()) foon::render_with_graphviz(path, arguments.render);
  }
  if (arguments.html && !arguments.folder.empty() && !reviewed.empty()) {
    foon::write_file_atomically(arguments.folder + "/index.html", foon::annotate::review_index(reviewed));
  }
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
  return foon::tool_main<Arguments>(tool, argc, argv, parse_arguments, run);
}
