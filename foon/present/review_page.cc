#include "foon/present/review_page.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foon/core/demonstration.h"
#include "foon/formats/writers.h"
#include "foon/present/detail/review_page_assets.h"
#include "foon/present/html.h"
#include "foon/present/review_yaml.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

using Json = nlohmann::ordered_json;

std::string time_text(const AnnotatedUnit& unit) {
  if (unit.start.assumed() && unit.end.assumed()) return "times assumed";
  const auto shown = [](const Time& time) { return time.assumed() ? std::string("assumed") : time.text; };
  return shown(unit.start) + "\u2013" + shown(unit.end);
}

/// Where each node of the page is: the subgraph's object index of each input and output.
struct Layout {
  Foon subgraph;
  std::vector<std::vector<std::size_t>> inputs, outputs;  // by unit
  std::vector<std::size_t> text_lines;                    // by unit: its line in the subgraph's text
};

/// The line of each unit's first object in the subgraph foon-annotate writes (id-less
/// text): what a FOON merged from those files names as the unit's source.
std::vector<std::size_t> text_lines(const Foon& subgraph) {
  std::vector<std::size_t> lines;
  const std::string text = write_foon(subgraph, Format::idless);
  std::size_t line = 1;
  bool unit_started = false;
  for (std::size_t at = 0; at < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view row(text.data() + at, end - at);
    if (row == "//") {
      unit_started = false;
    } else if (!unit_started && row.size() > 1 && row[0] == 'O' && row[1] == '\t') {
      lines.push_back(line);
      unit_started = true;
    }
    at = end + 1;
  }
  return lines;
}

Layout layout_of(const Annotation& annotation) {
  Layout layout{to_subgraph(annotation), {}, {}, {}};
  for (std::size_t u = 0; u < layout.subgraph.unit_count(); ++u) {
    layout.inputs.push_back(to_vector(layout.subgraph.unit_inputs(u)));
    layout.outputs.push_back(to_vector(layout.subgraph.unit_outputs(u)));
  }
  layout.text_lines = text_lines(layout.subgraph);
  return layout;
}

/// The node a diagnostic concerns: the object written last at or above its line within
/// the unit it falls in, else that unit; "" for none (a problem of the video block).
std::string target_of(const Annotation& annotation, const Layout& layout, std::size_t line) {
  std::string target;
  for (std::size_t u = 0; u < annotation.units.size(); ++u) {
    const AnnotatedUnit& unit = annotation.units[u];
    if (unit.line > line) break;
    target = "u" + std::to_string(u);
    for (const auto* side : {&unit.inputs, &unit.outputs}) {
      const auto& objects = side == &unit.inputs ? layout.inputs[u] : layout.outputs[u];
      for (std::size_t i = 0; i < side->size() && i < objects.size(); ++i) {
        if ((*side)[i].line <= line) target = "o" + std::to_string(objects[i]);
      }
    }
  }
  return target;
}

/// The video a page plays: a file in a <video>, a YouTube page in YouTube's player.
struct PageVideo {
  std::string source;                  ///< as written
  std::optional<std::string> url;      ///< where the page finds it; none: no safe link
  bool file = false;                   ///< a video file the page plays itself
  std::optional<std::string> youtube;  ///< the id, for YouTube's player
};

PageVideo page_video(const Annotation& annotation, const ReviewPageOptions& options) {
  PageVideo video;
  video.source = annotation.sources.empty() ? "" : annotation.sources.front();
  video.url = safe_link(video.source);
  if (!video.url) return video;
  if (is_video_file(*video.url) && is_local_path(*video.url)) {
    // A path is the annotation's, not the page's: the page may be written anywhere.
    if (!options.local_video_url.empty()) {
      video.url = options.local_video_url;
    } else if (!video.url->starts_with('/')) {
      video.url = options.media_base + *video.url;
    }
  }
  video.file = is_video_file(*video.url);
  video.youtube = youtube_id(*video.url);
  return video;
}

Json page_data(const Annotation& annotation, const Layout& layout, const std::vector<Diagnostic>& diagnostics,
               const std::vector<LineRange>& ranges, const PageVideo& video, bool old) {
  const Foon& foon = layout.subgraph;
  Json objects = Json::object(), units = Json::array();
  std::map<std::size_t, Json> made_by, used_by;
  for (std::size_t u = 0; u < annotation.units.size() && u < foon.unit_count(); ++u) {
    const AnnotatedUnit& unit = annotation.units[u];
    Json entry = {{"id", "u" + std::to_string(u)},
                  {"motion", unit.motion + (unit.composite ? "*" : "")},
                  {"time", time_text(unit)},
                  {"assumed", unit.start.assumed()},
                  {"line", unit.line},
                  {"lines", {ranges[u].first, ranges[u].last}},
                  {"text_line", u < layout.text_lines.size() ? layout.text_lines[u] : 0}};
    if (!unit.start.assumed()) {
      const std::optional<double> end = unit.end.assumed() ? std::nullopt : std::optional<double>(unit.end.seconds);
      entry["start"] = unit.start.seconds;
      if (end) entry["end"] = *end;
      if (const auto link = video.url ? video_link_at(*video.url, unit.start.seconds, end) : std::nullopt) {
        entry["link"] = *link;
      }
    }
    for (const auto* side : {&unit.inputs, &unit.outputs}) {
      const bool input = side == &unit.inputs;
      const auto& indices = input ? layout.inputs[u] : layout.outputs[u];
      Json ids = Json::array();
      for (std::size_t i = 0; i < side->size() && i < indices.size(); ++i) {
        const std::string id = "o" + std::to_string(indices[i]);
        ids.push_back(id);
        (input ? used_by : made_by)[indices[i]].push_back("u" + std::to_string(u));
        if (objects.contains(id)) continue;
        Json states = Json::array();
        for (const auto& state : (*side)[i].node.states) states.push_back(state_text(state));
        objects[id] = {{"id", id},
                       {"label", (*side)[i].node.label},
                       {"states", states},
                       {"goal", (*side)[i].node.is_goal()},
                       {"line", (*side)[i].line}};
      }
      entry[input ? "inputs" : "outputs"] = ids;
    }
    units.push_back(std::move(entry));
  }
  for (auto& [id, object] : objects.items()) {
    const std::size_t index = std::stoul(id.substr(1));
    object["made_by"] = made_by.count(index) ? made_by[index] : Json::array();
    object["used_by"] = used_by.count(index) ? used_by[index] : Json::array();
  }
  Json problems = Json::array();
  for (const auto& d : diagnostics) {
    // An old drawing's nodes are not where the file's lines are now: its problems stand at
    // their lines only.
    problems.push_back({{"severity", severity_name(d.severity)},
                        {"line", d.line},
                        {"column", d.column},
                        {"message", d.message},
                        {"target", old ? std::string() : target_of(annotation, layout, d.line)}});
  }
  Json objects_list = Json::array();
  for (auto& [id, object] : objects.items()) objects_list.push_back(object);
  return {{"video", annotation.video_id}, {"source", video.source}, {"old", old},
          {"objects", objects_list},      {"units", units},         {"problems", problems}};
}

/// The player: a <video> for a file, a box YouTube's player takes for a YouTube page.
std::string player_html(const PageVideo& video) {
  if (video.url && video.file) {
    return "<div id=\"player-box\" data-src=\"" + html_escape(*video.url) +
           "\"><video id=\"player\" controls preload=\"auto\" src=\"" + html_escape(*video.url) + "\"></video></div>\n";
  }
  if (video.youtube) {
    return "<div id=\"player-box\" data-src=\"" + html_escape(*video.url) +
           "\"><div id=\"youtube-player\" data-youtube-id=\"" + html_escape(*video.youtube) + "\"><a href=\"" +
           html_escape(*video.url) + "\">the video on YouTube</a> (its player needs the network)</div></div>\n";
  }
  return "<div id=\"player-box\" data-src=\"\"></div>\n";
}

std::string problems_html(const Json& problems) {
  std::ostringstream out;
  out << "<ul class=\"problems\" id=\"problems\">\n";
  for (const auto& problem : problems) {
    const std::string target = problem["target"];
    out << "<li class=\"" << problem["severity"].get<std::string>() << "\" data-target=\"" << target
        << "\"><a href=\"#yaml-" << problem["line"].get<std::size_t>() << "\">line "
        << problem["line"].get<std::size_t>() << "</a>: " << html_escape(problem["message"].get<std::string>())
        << "</li>\n";
  }
  if (problems.empty()) out << "<li>none</li>\n";
  out << "</ul>\n";
  return out.str();
}

std::string steps_html(const Json& data) {
  std::map<std::string, std::string> label_of;  // object id -> label, for the steps' text
  for (const auto& object : data["objects"]) label_of[object["id"].get<std::string>()] = object["label"];
  std::ostringstream out;
  out << "<ol class=\"steps\" id=\"steps\">\n";
  for (const auto& unit : data["units"]) {
    std::vector<std::string> in_labels, out_labels;
    for (const auto& id : unit["inputs"]) in_labels.push_back(html_escape(label_of.at(id.get<std::string>())));
    for (const auto& id : unit["outputs"]) out_labels.push_back(html_escape(label_of.at(id.get<std::string>())));
    const std::string id = unit["id"];
    // Anchors for a task tree page: by the YAML line, and by the line in the subgraph's text.
    out << "<li id=\"step-" << id << "\" data-unit=\"" << id << "\"><span id=\"line-" << unit["line"].get<std::size_t>()
        << "\"></span><span id=\"txt-line-" << unit["text_line"].get<std::size_t>() << "\"></span><b>"
        << html_escape(unit["motion"].get<std::string>()) << "</b> ";
    if (unit.contains("link")) {
      out << "<a data-unit=\"" << id << "\" href=\"" << html_escape(unit["link"].get<std::string>()) << "\">"
          << html_escape(unit["time"].get<std::string>()) << "</a>";
    } else {
      out << "<span class=\"assumed\">" << html_escape(unit["time"].get<std::string>()) << "</span>";
    }
    out << ": " << join(in_labels, ", ") << " \u2192 " << join(out_labels, ", ") << " (line "
        << unit["line"].get<std::size_t>() << ")</li>\n";
  }
  out << "</ol>\n";
  return out.str();
}

constexpr const char* legend =
    "<p class=\"legend\"><span style=\"background:#9be39b;border-radius:50%\">object</span> an object in its "
    "states, <span style=\"background:#ffd54f;border-radius:50%;font-weight:bold\">goal</span> the goal, "
    "<span style=\"background:#f28b82\">motion</span> a unit's motion and times (a click plays it), "
    "<span style=\"border:2px dashed #d97706\">node</span> one with a problem, "
    "<span style=\"border:3px solid #1a56db\">now</span> the unit the video is in.</p>\n";

}  // namespace

std::string review_dot(const Annotation& annotation) {
  const Layout layout = layout_of(annotation);
  std::ostringstream out;
  // Units in the order the video shows them (seen_keys, as foon-merge -f dot draws them),
  // and dot keeping each node's out-edges in that order, so that the steps of the video
  // keep their order wherever the graph leaves a choice.
  out << "digraph video {\n  rankdir=TB;\n  ordering=out;\n  node [fontname=\"Helvetica\", fontsize=11];\n";
  std::vector<std::size_t> units(std::min(annotation.units.size(), layout.inputs.size()));
  for (std::size_t u = 0; u < units.size(); ++u) units[u] = u;
  units = in_seen_order(layout.subgraph, std::move(units));
  std::map<std::size_t, bool> drawn;
  for (const std::size_t u : units) {
    const AnnotatedUnit& unit = annotation.units[u];
    for (const auto* side : {&unit.inputs, &unit.outputs}) {
      const auto& indices = side == &unit.inputs ? layout.inputs[u] : layout.outputs[u];
      for (std::size_t i = 0; i < side->size() && i < indices.size(); ++i) {
        if (drawn[indices[i]]) continue;
        drawn[indices[i]] = true;
        std::string label = dot_wrapped((*side)[i].node.label);
        for (const auto& state : (*side)[i].node.states) label += "\\n" + dot_wrapped(state_text(state));
        // The goal as task-tree pages draw it (foon/formats/dot_writer.cc): gold and bold.
        const bool goal = (*side)[i].node.is_goal();
        out << "  o" << indices[i] << " [id=\"o" << indices[i] << "\", shape=ellipse, "
            << (goal ? "style=\"filled,bold\", fillcolor=\"#ffd54f\"" : "style=filled, fillcolor=\"#9be39b\"")
            << ", label=\"" << label << "\"];\n";
      }
    }
    out << "  u" << u << " [id=\"u" << u << "\", shape=box, style=filled, fillcolor=\"#f28b82\", label=\""
        << dot_escape(unit.motion + (unit.composite ? "*" : "")) << "\\n"
        << dot_escape(time_text(unit)) << "\"];\n";
    for (const auto input : layout.inputs[u]) out << "  o" << input << " -> u" << u << ";\n";
    for (const auto output : layout.outputs[u]) out << "  u" << u << " -> o" << output << ";\n";
  }
  out << "}\n";
  return out.str();
}

std::string review_page(const ReviewedFile& reviewed, const DrawSvg& draw, const ReviewPageOptions& options) {
  // What is drawn: the file, or when it has errors (or dot did not draw it) its last
  // version that was (old); a file that reads but was not drawn, and has no such version,
  // is shown without a drawing.
  const bool undrawn = !options.drawing_problem.empty();
  const ReviewedFile* drawn = reviewed.annotation && !undrawn ? &reviewed : nullptr;
  if (!drawn && options.last_good && options.last_good->annotation) drawn = options.last_good;
  if (!drawn && reviewed.annotation) drawn = &reviewed;
  const bool old = drawn != nullptr && drawn != &reviewed;
  const bool figure = drawn != nullptr && (old || !undrawn);
  const Annotation* annotation = drawn ? &*drawn->annotation : nullptr;
  const std::string& file = reviewed.file;
  const std::string title = annotation ? (annotation->title.empty() ? annotation->video_id : annotation->title) : file;

  Json data = {{"video", ""},
               {"source", ""},
               {"old", false},
               {"objects", Json::array()},
               {"units", Json::array()},
               {"problems", Json::array()}};
  PageVideo video;
  std::optional<Layout> layout;
  if (annotation) {
    layout = layout_of(*annotation);
    video = page_video(*annotation, options);
    data =
        page_data(*annotation, *layout, reviewed.diagnostics, unit_line_ranges(drawn->text, *annotation), video, old);
  } else {
    for (const auto& d : reviewed.diagnostics) {
      data["problems"].push_back({{"severity", severity_name(d.severity)},
                                  {"line", d.line},
                                  {"column", d.column},
                                  {"message", d.message},
                                  {"target", ""}});
    }
  }

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
      << " \u2014 FOON review</title>\n<style>" << detail::review_page_style << "</style>\n</head>\n<body";
  if (!options.live_version_url.empty()) {
    out << " data-live=\"" << html_escape(options.live_version_url) << "\" data-version=\""
        << html_escape(options.version) << "\"";
  }
  out << ">\n<main>\n<div id=\"content\">\n<h1 id=\"title\">" << html_escape(title) << "</h1>\n<p id=\"summary\">"
      << html_escape(file);
  if (!annotation) {
    out << ": not valid, so not drawn. Its problems, also shown at their lines beside:</p>\n"
        << problems_html(data["problems"]);
  } else {
    out << (video.source.empty() ? "" : ", video ");
    if (video.url) {
      out << "<a href=\"" << html_escape(*video.url) << "\">" << html_escape(video.source) << "</a>";
    } else {
      out << html_escape(video.source);
    }
    out << ": " << counted(annotation->units.size(), "unit") << ", " << counted(reviewed.diagnostics.size(), "problem")
        << ".</p>\n";
    if (old && !undrawn) {
      out << "<p id=\"stale\" class=\"stale\" role=\"status\">The file does not read now ("
          << counted(count_errors(reviewed.diagnostics), "error")
          << ", at their lines beside): the drawing and the steps are of its last version that did, "
             "and are old.</p>\n";
    } else if (undrawn) {
      out << "<p id=\"stale\" class=\"stale\" role=\"status\">";
      if (!reviewed.annotation) {
        out << "The file does not read now (" << counted(count_errors(reviewed.diagnostics), "error")
            << ", at their lines beside), and its last version that did was not drawn: ";
      } else {
        out << "The file as it is now was not drawn: ";
      }
      out << html_escape(options.drawing_problem)
          << (old ? ". The drawing and the steps are of an earlier version, and are old.</p>\n" : ".</p>\n");
    }
    if (figure) {
      out << "<figure id=\"drawing\"" << (old ? " class=\"old\"" : "") << " aria-label=\"the video's subgraph"
          << (old ? ", as the file was before its last save" : "") << "\">\n"
          << draw(review_dot(*annotation)) << "</figure>\n";
    }
    out << legend << "<h2>Steps</h2>\n" << steps_html(data) << "<h2>Problems</h2>\n" << problems_html(data["problems"]);
  }
  out << "</div>\n</main>\n<aside>\n"
      << player_html(video) << "<section id=\"yaml-box\" aria-label=\"the annotation\">"
      << "<h2>" << html_escape(file) << "</h2>\n"
      << yaml_listing(reviewed.text, reviewed.diagnostics) << "</section>\n"
      << "<div id=\"details\" aria-live=\"polite\"><p>Click a node, or reach one with Tab, to see its label, states, "
         "the units that make and use it, and its YAML line; a motion also plays its part of the video.</p></div>\n"
      << "</aside>\n";
  out << "<script type=\"application/json\" id=\"review-data\">"
      << json_for_script(data.dump(-1, ' ', false, Json::error_handler_t::replace)) << "</script>\n";
  out << "<script>" << detail::review_page_script << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace foon::annotate
