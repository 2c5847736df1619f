#pragma once
/// A video's review page (foon-annotate --format html): one self-contained HTML file with
/// the video's player (an HTML5 <video> for a video file, YouTube's embedded player for a
/// YouTube page, the one script the page may load), the subgraph drawn as the paper's
/// Fig. 2 (objects as green ellipses with their states, the goal gold, motions as red
/// boxes with their times), the annotation's YAML, numbered, with every problem at its
/// line, and the steps listed as text. A click on a motion, or on its step, plays the
/// video from the unit's start; while the video is within a unit, its motion and its YAML
/// lines are highlighted. Every diagnostic is listed and marked on the node or unit it
/// concerns; a node clicked or focused shows its label, states, the units that make and
/// use it, and its YAML line. Every node can be reached with Tab, and everything from the
/// annotation is escaped. Without a network everything but YouTube's player works.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// Lays out DOT text as SVG (present/graphviz.h's draw_svg; a test may pass another).
using DrawSvg = std::function<std::string(const std::string& dot)>;

/// An annotation file as read: its text, and what reading it gave.
struct ReviewedFile {
  std::string file;                      ///< as diagnostics name it
  std::string text;                      ///< the YAML
  std::optional<Annotation> annotation;  ///< none when the file has errors
  std::vector<Diagnostic> diagnostics;
};

struct ReviewPageOptions {
  /// A video file named by a relative path is relative to the annotation: this is the way
  /// from the page's folder to the annotation's ("../../videos_annotations/"), "" when they
  /// are one folder.
  std::string media_base;
  /// When set, the URL of a video file named by a path (relative or absolute) instead of
  /// that path: where foon-annotate --serve serves it.
  std::string local_video_url;
  /// When the file has errors, its last version that had none: drawn (marked old) beside
  /// the problems of the file as it is now.
  const ReviewedFile* last_good = nullptr;
  /// When set, dot did not draw the file as it is (it failed, or took longer than the
  /// server allows): why, said where the drawing goes. last_good is then the last version
  /// that was drawn, drawn instead (marked old), or none.
  std::string drawing_problem;
  /// When set, the page asks this URL for the file's version every 300 ms and, when it is
  /// no longer `version`, fetches itself again and replaces its drawing, steps, problems
  /// and YAML in place, the player and the scroll left as they are (--serve).
  std::string live_version_url;
  std::string version;
};

/// The page. Without an annotation (and no last good version) it lists the problems and
/// shows the YAML with them.
std::string review_page(const ReviewedFile& reviewed, const DrawSvg& draw, const ReviewPageOptions& options = {});

/// One line of the index page of a folder of review pages.
struct ReviewEntry {
  std::string page;   ///< the page's file name ("greek-salad.html"), or its URL
  std::string title;  ///< the video's title, or its id, or the file
  std::size_t units = 0, errors = 0, warnings = 0;
};

/// The index of the pages: each video with its units and problems, linked.
std::string review_index(const std::vector<ReviewEntry>& entries);

/// The DOT of the drawing: object node i is "o<i>" (the subgraph's object index), the motion
/// of unit u is "u<u>"; a goal object (goal: true) is gold, as on task-tree pages.
std::string review_dot(const Annotation& annotation);

/// The way from one folder to another, for ReviewPageOptions::media_base: "" for the same
/// folder, else ending in '/', each byte a URL's path cannot hold percent-encoded.
std::string media_base_between(const std::string& page_folder, const std::string& annotation_folder);

}  // namespace foon::annotate
