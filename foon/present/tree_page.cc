#include "foon/present/tree_page.h"

#include <set>
#include <sstream>

#include "foon/core/demonstration.h"
#include "foon/formats/writers.h"
#include "foon/present/graphviz.h"
#include "foon/present/html.h"
#include "foon/util/text_util.h"

namespace foon::retrieve {

namespace {

std::string object_list(const search::Problem& problem, const std::vector<std::size_t>& objects) {
  std::string out = "<ul>\n";
  for (const auto object : objects) out += "<li>" + html_escape(describe(problem.foon().object(object))) + "</li>\n";
  if (objects.empty()) out += "<li>none</li>\n";
  return out + "</ul>\n";
}

/// "chop: knife, cucumber → cucumber (chopped)", as text.
std::string step_text(const FunctionalUnit& unit) {
  std::vector<std::string> ins, outs;
  for (const auto& input : unit.inputs) ins.push_back(html_escape(describe(input)));
  for (const auto& output : unit.outputs) outs.push_back(html_escape(describe(output)));
  return "<b>" + html_escape(unit.motion.label) + "</b>: " + join(ins, ", ") + " \u2192 " + join(outs, ", ");
}

/// How many of a step's demonstrations its page links before it counts the rest.
constexpr std::size_t demonstrations_shown = 10;

/// One demonstration of a step: the video at the step's start (a YouTube page at t=, a
/// video file with the media fragment #t=start,end), and its step on the video's review
/// page when review_pages says where those are.
std::string seen_in(const Demonstration& seen, const std::string& review_pages) {
  const std::string span = time_span_text(seen);
  const std::string name = html_escape(seen.video_id.empty() ? seen.video : seen.video_id);
  const std::string shown = name + (span == "?" ? "" : " " + html_escape(span));
  const auto clip = seen.start_s ? video_link_at(seen.video, *seen.start_s, seen.end_s) : safe_link(seen.video);
  // A video not known (a file read, not an annotation's source) is no link.
  std::string text =
      clip && seen.video_known ? "<a class=\"clip\" href=\"" + html_escape(*clip) + "\">" + shown + "</a>" : shown;
  // Read from the annotation, the line is its YAML line; from the subgraph's text, that.
  const std::string anchor = (seen.file.ends_with(".yaml") || seen.file.ends_with(".yml") ? "#line-" : "#txt-line-") +
                             std::to_string(seen.line);
  const auto review = review_pages.empty() ? std::nullopt : safe_link(review_pages + seen.video_id + ".html" + anchor);
  const std::string line = "line " + std::to_string(seen.line);
  text += " (" + (review ? "<a class=\"source\" href=\"" + html_escape(*review) + "\">" + line + "</a>" : line) + ")";
  return text;
}

}  // namespace

std::string tree_page(const search::Problem& problem, const Answer& answer, const std::string& review_pages) {
  const Foon& foon = problem.foon();
  std::ostringstream out;
  const std::string goal = describe(foon.object(answer.goal_object()));
  const std::string method = search::method_info(answer.method).name;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(goal) << " by "
      << html_escape(method)
      << " \u2014 FOON task tree</title>\n"
      // The drawing fits the page's width (the goal, at its top, in view when the page
      // opens); the browser's zoom enlarges it, and the steps below say it all in words.
      << "<style>body{font:15px/1.45 system-ui,sans-serif;margin:1rem 1.5rem}h1{font-size:1.3rem;margin:.2rem 0}"
         "figure{margin:0;border:1px solid #eee}figure svg{display:block;max-width:100%;height:auto;margin:0 auto}"
         "ol li{margin:.3rem 0}.sources{color:#555}</style>\n"
      << "</head>\n<body>\n<main>\n<h1>" << html_escape(goal) << " by " << html_escape(method)
      << "</h1>\n<p id=\"verdict\">" << html_escape(answer.verdict(problem)) << "</p>\n";
  const auto& steps = answer.check.executable ? answer.check.execution_order : answer.result.units;
  if (!steps.empty()) {
    Foon tree(foon.model());  // its objects those the search told apart
    for (const auto unit : steps) tree.add_unit(foon.unit(unit));
    tree.build_index();
    // (The tree's own index of the goal: found by the model's key, whatever the order its
    // states are written in there.)
    const auto goal_in_tree = tree.find_object(foon.object(answer.goal_object()));
    out << "<figure aria-label=\"the task tree\">\n"
        << draw_svg(write_dot(tree, {.made_on_top = true, .goal = goal_in_tree})) << "</figure>\n";
  }
  out << "<h2>" << (answer.check.executable ? "Steps, in the order to do them" : "Steps")
      << "</h2>\n<ol class=\"steps\">\n";
  // From the kitchen: what a step takes that the kitchen holds and no step before it made
  // (a later step may make it again: an empty pan, washed, is still the kitchen's first).
  std::set<std::size_t> made;
  std::vector<std::size_t> provided;
  std::set<std::size_t> seen;
  for (const auto unit : steps) {
    const FunctionalUnit step = foon.unit(unit);
    out << "<li class=\"step\">" << step_text(step);
    std::vector<std::string> sources;
    const auto demonstrations = demonstrations_of(step);
    for (std::size_t i = 0; i < demonstrations.size() && i < demonstrations_shown; ++i) {
      sources.push_back(seen_in(demonstrations[i], review_pages));
    }
    if (demonstrations.size() > demonstrations_shown) {
      sources.push_back("and " + std::to_string(demonstrations.size() - demonstrations_shown) +
                        " more (--format json or clips lists every one)");
    }
    if (!sources.empty()) out << "<br><span class=\"sources\">seen in " << join(sources, ", ") << "</span>";
    out << "</li>\n";
    for (const auto input : problem.explored_inputs(unit)) {
      if (problem.in_kitchen(input) && !made.count(input) && seen.insert(input).second) provided.push_back(input);
    }
    for (const auto output : problem.outputs(unit)) made.insert(output);
  }
  out << "</ol>\n";
  if (!answer.check.left_out.empty()) {  // in the tree, not in the steps to do
    out << "<h2>Left out: steps the goal does not need, which cannot run</h2>\n<ul class=\"left-out\">\n";
    for (const auto unit : answer.check.left_out) out << "<li>" << step_text(foon.unit(unit)) << "</li>\n";
    out << "</ul>\n";
  }
  out << "<h2>From the kitchen</h2>\n" << object_list(problem, provided);
  // What stands between the kitchen and the goal: what it lacks (the verdict's list,
  // whole, the same for every method), or the loop every way leans on; else what the
  // tree lacks, or its loop. (No tree of a goal the kitchen can make: a search cut short,
  // as the verdict says.)
  const auto lacking = answer.lacking(problem);
  const auto loop = answer.loop(problem);
  if (!lacking.empty()) {
    out << "<h2>Missing</h2>\n" << object_list(problem, lacking);
  } else if (answer.result.outcome == search::SearchResult::Outcome::found && !answer.check.complete) {
    out << "<h2>Missing</h2>\n" << object_list(problem, answer.check.missing);
  }
  if (!loop.empty()) out << "<h2>Waiting on each other (a loop)</h2>\n" << object_list(problem, loop);
  out << "</main>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace foon::retrieve
