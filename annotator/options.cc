#include "annotator/options.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "cli/command_line.h"
#include "cli/run_tool.h"
#include "foon/annotation/segments/draft_run.h"
#include "foon/present/review_server.h"

namespace foon::annotator {

namespace {

/// The formats a subgraph is written in (the library's names, formats.h), and the page.
foon::cli::Choice subgraph_format_choice() {
  std::vector<std::string> names;
  for (const auto format : {foon::Format::idless, foon::Format::lab, foon::Format::json, foon::Format::dot}) {
    names.push_back(foon::format_name(format));
  }
  names.emplace_back("html");
  return {"format", names, ""};
}

}  // namespace

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  foon::cli::CommandLine command_line(
      {tool,
       R"(Usage: foon-annotate FILE.yaml... [-o OUT | -d DIR] [--format F] [--index DIR] [--check]
       foon-annotate --import FILE [-o OUT.yaml]
       foon-annotate --new ID --source URL [--title T] [--schema PATH] [-o OUT.yaml]
       foon-annotate --segments FILE... -d DIR [--verbs FILE] [--nouns FILE] [--source URL]
       foon-annotate --serve FILE.yaml...|DIR [--port N] [--bind ADDRESS] [--vocabulary PATH]
)",
       R"(Turns the YAML annotation of each cooking video into that video's FOON subgraph, after
validating it: every problem of every file is reported, as "FILE:LINE:COL: sentence".
"-" reads standard input.
)",
       R"(  0  written (warnings allowed)
  2  usage error
  3  an annotation is invalid, or a draft given without --drafts: nothing is
     written for that file; the others are still turned into subgraphs; with -d,
     two annotations of one video id: nothing is written; --segments: a segments
     file or a map is invalid, and no draft is written; --serve: a file or folder
     to serve does not exist, or the folder holds no annotation
  4  an output could not be written (--new, --segments: a file exists), and none
     was; --serve: the address and port could not be had
 70  internal error: a bug of the tool's own, not of its input (please report it)
)"});
  command_line.operands("FILE", arguments.files);
  command_line.option("-o,--output", "OUT",
                      "write the subgraph to OUT (one input file only); default, and '-': stdout. Every output of "
                      "a run (-o, -d's files) is replaced only once all are written, or none is; one that is a FIFO "
                      "or a device is written into, a symbolic link's file replaced",
                      arguments.output);
  command_line.option("-d,--dir", "DIR", "write DIR/<video id>.<txt|json|dot>, one file a video", arguments.folder,
                      foon::cli::Completes::folder);
  command_line.option("-f,--format", "F",
                      "idless (default; the revised lab subgraphs' dialect), lab (ids from --index; new labels get "
                      "new ids, reported), json, dot, or html: a review page (the subgraph drawn by Graphviz's dot, "
                      "each motion linked to the video at its time, every problem marked on its node), written for "
                      "an invalid annotation too, its problems listed; with -d, also DIR/index.html, the pages' index",
                      subgraph_format_choice(), [&](const std::string& name) {
                        arguments.html = name == "html";
                        if (!arguments.html) arguments.format = *foon::parse_format(name);
                      });
  command_line.option(
      "--vocabulary", "PATH",
      "check the labels (objects, states and relations, motions, related objects, ingredients) "
      "against PATH: a folder of annotations (and its labels.yaml), a folder of the lab's index "
      "files, an annotation, a FOON or a pack. Default: the other annotations of each file's folder and its "
      "labels.yaml. A label they do not use is a warning when it is near ones they use, naming "
      "them, else a note",
      arguments.vocabulary);
  command_line.option("--index", "DIR",
                      "vocabulary index: lab output takes its ids from it, and (without --vocabulary) the labels "
                      "are checked against it",
                      arguments.index_folder, foon::cli::Completes::folder);
  command_line.flag("--check",
                    "validate only; write nothing. A draft passes, with a line saying what it still needs "
                    "('a draft of 68 units: 41 need their input states, ...')",
                    arguments.check_only);
  command_line.flag("-q,--quiet", "print errors only, not warnings and notes", arguments.quiet);
  command_line.flag("--drafts",
                    "convert drafts (draft: true) as they are: their subgraphs say they are drafts, and foon-merge "
                    "takes them only with --drafts",
                    arguments.drafts);
  command_line.flag("--list-drafts",
                    "print which of FILE... (a folder: its *.yaml) are drafts, one a line, and convert nothing",
                    arguments.list_drafts);
  command_line.flag("--segments",
                    "FILE... are timestamped segments (EPIC-KITCHENS CSVs, ELAN tab-delimited exports, VIA 3 "
                    "projects, told apart by their header or shape): write one draft annotation a video, "
                    "DIR/<video id>.yaml, one unit a segment at its times as written, its narration as the unit's "
                    "note, what it cannot say marked todo; no file is replaced, and all drafts are written or none",
                    arguments.segments);
  command_line.option("--verbs", "FILE",
                      "--segments: the verbs map (default: the one shipped, PREFIX/share/foon/segments/verbs.yaml "
                      "for an installed foon-annotate)",
                      arguments.verbs);
  command_line.option("--nouns", "FILE", "--segments: the nouns map (default: the one shipped, beside verbs.yaml)",
                      arguments.nouns);
  command_line.option("--render", "png|svg", "with --format dot and -o or -d: also draw each file with Graphviz's dot",
                      {"picture format", {"png", "svg"}, ""},
                      [&](const std::string& name) { arguments.render = name; });
  command_line.option("--import", "FILE", "write FILE (any FOON dialect) as annotation YAML", arguments.import_file);
  command_line.option(
      "--new", "ID",
      "write the skeleton of a new video's annotation (the editor's modeline, the video block, one unit with every "
      "key), valid as it stands; -o never replaces an existing file",
      [&](const std::string& id) {
        if (!arguments.new_video) arguments.new_video.emplace();
        arguments.new_video->id = id;
      },
      foon::cli::Completes::nothing);
  // --source, --title and --schema fill in the --new before them.
  const auto new_field = [&](const char* option, std::string foon::annotate::NewVideo::*field) {
    return [&arguments, option, field](const std::string& value) {
      if (!arguments.new_video) throw foon::UsageError{std::string(option) + " goes with --new, which must come first"};
      (*arguments.new_video).*field = value;
    };
  };
  command_line.option(
      "--source", "URL",
      "--new: where the video is (a YouTube page, a video file); --segments: the video of an ELAN export (its "
      "file name, without the extension, is the video id), for one without a media line",
      [&](const std::string& value) {
        if (arguments.new_video) {
          arguments.new_video->source = value;
        } else {
          arguments.source = value;
        }
      },
      foon::cli::Completes::nothing);
  command_line.option("--title", "T", "--new: the video's title",
                      new_field("--title", &foon::annotate::NewVideo::title), foon::cli::Completes::nothing);
  command_line.option("--schema", "PATH",
                      "--new: the schema the modeline names (default: the installed one, "
                      "PREFIX/share/foon/schemas/annotation.schema.json, for an installed foon-annotate; else "
                      "../schemas/annotation.schema.json, as from videos_annotations/)",
                      [&, set = new_field("--schema", &foon::annotate::NewVideo::schema)](const std::string& path) {
                        set(path);
                        arguments.schema_given = true;
                      });
  command_line.flag("--with-rates", "--new: the unit names its actor and success rate too (which --assist weighs)",
                    [&](const std::string&) {
                      if (!arguments.new_video)
                        throw foon::UsageError{"--with-rates goes with --new, which must come first"};
                      arguments.new_video->with_rates = true;
                    });
  command_line.flag(
      "--serve",
      "serve the files' review pages (a folder: each *.yaml and *.yml in it but labels.yaml, as it holds them "
      "at the start) on "
      "http://127.0.0.1:PORT/ (the first line printed), an index at /, and the local video files they "
      "name; an open page follows its file as it is saved, without a reload (a save that does not read "
      "shows its problems beside the last drawing, marked old; so does a drawing dot does not make within 10 s); "
      "until Ctrl-C or SIGTERM (exit 0)",
      arguments.serve);
  command_line.option(
      "--port", "N", "--serve: the port (default: a free one)",
      [&](const std::string& text) {
        unsigned long port = 0;
        std::size_t used = 0;
        try {
          port = std::stoul(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || port > 65535 || !std::isdigit(static_cast<unsigned char>(text[0])))
          throw foon::UsageError{"--port takes a port number from 0 to 65535, not '" + text + "'"};
        arguments.port = static_cast<std::uint16_t>(port);
      },
      foon::cli::Completes::nothing);
  command_line.option(
      "--bind", "ADDRESS",
      "--serve: the address to listen on (default 127.0.0.1, this machine only). On any other, which others reach, "
      "only the videos inside the served annotations' folders are served (symbolic links resolved): one named by "
      "an absolute path, by '../' or through a link out is 403",
      [&](const std::string& address) {
        if (const auto problem = foon::annotate::bind_address_problem(address)) throw foon::UsageError{*problem};
        arguments.bind = address;
        arguments.bind_given = true;
      },
      foon::cli::Completes::nothing);
  if (!command_line.parse(argc, argv)) return std::nullopt;
  if ((arguments.port || arguments.bind_given) && !arguments.serve)
    throw foon::UsageError{"--port and --bind go with --serve"};
  if (!arguments.source.empty() && !arguments.segments) {
    throw foon::UsageError{"--source goes with --new (which must come first) or --segments"};
  }
  if ((!arguments.verbs.empty() || !arguments.nouns.empty()) && !arguments.segments) {
    throw foon::UsageError{"--verbs and --nouns go with --segments"};
  }
  if (arguments.segments) {
    if (arguments.new_video || !arguments.import_file.empty() || arguments.list_drafts || arguments.serve) {
      throw foon::UsageError{
          "--segments makes drafts of segments files, and goes with neither --new, --import, --list-drafts nor "
          "--serve"};
    }
    if (arguments.files.empty()) throw foon::UsageError{"--segments needs the segments FILE... to read"};
    if (arguments.folder.empty() && !arguments.check_only) {
      throw foon::UsageError{"--segments writes one draft a video: give -d DIR"};
    }
    if (!arguments.output.empty()) throw foon::UsageError{"--segments writes DIR/<video id>.yaml: give -d DIR, not -o"};
    return arguments;
  }
  if (arguments.list_drafts) {
    if (arguments.serve) throw foon::UsageError{"--list-drafts prints file names and serves nothing"};
    if (arguments.files.empty()) throw foon::UsageError{"--list-drafts needs the annotations or folders to look at"};
    return arguments;
  }
  if (arguments.serve) {
    if (arguments.new_video || !arguments.import_file.empty() || !arguments.output.empty() ||
        !arguments.folder.empty() || arguments.check_only || !arguments.render.empty()) {
      throw foon::UsageError{
          "--serve serves pages and writes nothing: it takes annotations, --port, --bind, --vocabulary, --index"};
    }
    if (arguments.files.empty()) throw foon::UsageError{"--serve needs annotation files or a folder of them"};
    return arguments;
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

}  // namespace foon::annotator
