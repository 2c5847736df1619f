#pragma once
/// A video's review page (foon-annotate --format html): one self-contained HTML file (no
/// network) with the subgraph drawn as the paper's Fig. 2 (objects as green ellipses with
/// their states, motions as red boxes with their times), every motion linked to the video
/// at its start, every diagnostic listed and marked on the node or unit it concerns, and,
/// for a node clicked or focused, its label, states, the units that make and use it, and
/// the YAML line it was written on. The steps are listed as text too, every node can be
/// reached with Tab, and everything from the annotation is escaped.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// Lays out DOT text as SVG (present/graphviz.h's draw_svg; a test may pass another).
using DrawSvg = std::function<std::string(const std::string& dot)>;

/// The page. annotation: none when the file has errors (the page then lists them alone).
std::string review_page(const std::optional<Annotation>& annotation, const std::vector<Diagnostic>& diagnostics,
                        const std::string& file, const DrawSvg& draw);

/// One line of the index page of a folder of review pages.
struct ReviewEntry {
  std::string page;   ///< the page's file name ("greek-salad.html")
  std::string title;  ///< the video's title, or its id, or the file
  std::size_t units = 0, errors = 0, warnings = 0;
};

/// The index of the pages: each video with its units and problems, linked.
std::string review_index(const std::vector<ReviewEntry>& entries);

/// The DOT of the drawing: object node i is "o<i>" (the subgraph's object index), the motion
/// of unit u is "u<u>".
std::string review_dot(const Annotation& annotation);

}  // namespace foon::annotate
