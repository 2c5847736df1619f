#include "foon/present/review_page.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foon/core/demonstration.h"
#include "foon/formats/writers.h"
#include "foon/present/html.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

/// "1 unit", "2 units".
std::string counted(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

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

Json page_data(const Annotation& annotation, const Layout& layout, const std::vector<Diagnostic>& diagnostics) {
  const Foon& foon = layout.subgraph;
  const std::string source = annotation.sources.empty() ? "" : annotation.sources.front();
  Json objects = Json::object(), units = Json::array();
  std::map<std::size_t, Json> made_by, used_by;
  for (std::size_t u = 0; u < annotation.units.size() && u < foon.unit_count(); ++u) {
    const AnnotatedUnit& unit = annotation.units[u];
    Json entry = {{"id", "u" + std::to_string(u)},
                  {"motion", unit.motion + (unit.composite ? "*" : "")},
                  {"time", time_text(unit)},
                  {"assumed", unit.start.assumed()},
                  {"line", unit.line},
                  {"text_line", u < layout.text_lines.size() ? layout.text_lines[u] : 0}};
    if (!unit.start.assumed()) {
      const std::optional<double> end = unit.end.assumed() ? std::nullopt : std::optional<double>(unit.end.seconds);
      if (const auto link = video_link_at(source, unit.start.seconds, end)) {
        entry["link"] = *link;
        entry["start"] = unit.start.seconds;
        if (end) entry["end"] = *end;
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
        objects[id] = {{"id", id}, {"label", (*side)[i].node.label}, {"states", states}, {"line", (*side)[i].line}};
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
    problems.push_back({{"severity", severity_name(d.severity)},
                        {"line", d.line},
                        {"column", d.column},
                        {"message", d.message},
                        {"target", target_of(annotation, layout, d.line)}});
  }
  Json objects_list = Json::array();
  for (auto& [id, object] : objects.items()) objects_list.push_back(object);
  return {{"video", annotation.video_id},
          {"source", source},
          {"objects", objects_list},
          {"units", units},
          {"problems", problems}};
}

constexpr const char* style = R"(
body{font:15px/1.45 system-ui,sans-serif;margin:0;display:grid;grid-template-columns:minmax(0,1fr) 18rem;min-height:100vh}
main{padding:1rem 1.5rem;min-width:0}aside{border-left:1px solid #ccc;padding:1rem;background:#fafafa;position:sticky;top:0;height:100vh;box-sizing:border-box;overflow:auto}
h1{font-size:1.3rem;margin:.2rem 0}figure{margin:0;border:1px solid #eee}figure svg{display:block;max-width:100%;height:auto;margin:0 auto}
.legend span{display:inline-block;padding:0 .4rem;margin:.1rem .2rem .1rem 0;border:1px solid #555}
g.node{cursor:pointer}g.node:focus{outline:none}g.node:focus>ellipse,g.node:focus>polygon{stroke:#1a56db;stroke-width:4}
g.node.has-problem>ellipse,g.node.has-problem>polygon{stroke:#d97706;stroke-width:3;stroke-dasharray:5 3}
.problems li.error{color:#b91c1c}.problems li.warning{color:#92400e}button.link{background:none;border:0;color:#1a56db;text-decoration:underline;cursor:pointer;font:inherit;padding:0}
ol.steps li{margin:.2rem 0}.assumed{color:#666;font-style:italic}video{max-width:100%}
)";

constexpr const char* script = R"(
const data = JSON.parse(document.getElementById('review-data').textContent);
const units = Object.fromEntries(data.units.map(u => [u.id, u]));
const objects = Object.fromEntries(data.objects.map(o => [o.id, o]));
const details = document.getElementById('details');
const player = document.getElementById('player');
const name = id => id.startsWith('u') ? units[id].motion + ' (' + units[id].time + ')' : objects[id].label;
function item(list, text, id) {
  const li = document.createElement('li');
  if (id) { const b = document.createElement('button'); b.className = 'link'; b.textContent = text; b.onclick = () => show(id, true); li.append(b); }
  else li.textContent = text;
  list.append(li);
}
function section(title, ids) {
  const h = document.createElement('h3'); h.textContent = title; details.append(h);
  const ul = document.createElement('ul'); ids.forEach(id => item(ul, name(id), id)); if (!ids.length) item(ul, 'none'); details.append(ul);
}
function seek(unit, event) {
  if (player && unit.start !== undefined) { event.preventDefault(); player.currentTime = unit.start; player.play(); }
}
function show(id, focus) {
  details.replaceChildren();
  const h = document.createElement('h2'); h.textContent = name(id); details.append(h);
  if (id.startsWith('u')) {
    const u = units[id];
    const p = document.createElement('p');
    if (u.link) { const a = document.createElement('a'); a.href = u.link; a.textContent = 'watch from ' + u.time; a.onclick = e => seek(u, e); p.append(a); }
    else { p.textContent = u.time; p.className = 'assumed'; }
    details.append(p); section('inputs', u.inputs); section('outputs', u.outputs);
  } else {
    const o = objects[id];
    section('states', []); details.lastChild.replaceChildren(); o.states.forEach(s => item(details.lastChild, s)); if (!o.states.length) item(details.lastChild, 'none');
    section('made by', o.made_by); section('used by', o.used_by);
  }
  const line = document.createElement('p'); line.textContent = 'YAML line ' + (id.startsWith('u') ? units[id] : objects[id]).line; details.append(line);
  const mine = data.problems.filter(p => p.target === id);
  if (mine.length) { const h3 = document.createElement('h3'); h3.textContent = 'problems'; details.append(h3); const ul = document.createElement('ul'); mine.forEach(p => item(ul, 'line ' + p.line + ': ' + p.message)); details.append(ul); }
  const node = document.getElementById(id); if (focus && node) node.focus();
}
for (const g of document.querySelectorAll('svg g.node')) {
  const id = g.id, known = units[id] || objects[id];
  if (!known) continue;
  g.setAttribute('tabindex', '0'); g.setAttribute('role', 'button');
  g.setAttribute('aria-label', (id.startsWith('u') ? 'motion ' : 'object ') + name(id));
  g.dataset.kind = id.startsWith('u') ? 'motion' : 'object';
  g.addEventListener('click', () => show(id, false));
  g.addEventListener('focus', () => show(id, false));
  g.addEventListener('keydown', e => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); show(id, false); } });
}
for (const p of data.problems) {
  const node = p.target && document.getElementById(p.target);
  if (node) { node.classList.add('has-problem'); node.dataset.problems = (Number(node.dataset.problems || 0) + 1).toString(); }
}
for (const a of document.querySelectorAll('a[data-unit]')) a.onclick = e => seek(units[a.dataset.unit], e);
document.body.dataset.ready = 'true';
document.body.dataset.readyMs = Math.round(performance.now()).toString();  // since the page was asked for
)";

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
        out << "  o" << indices[i] << " [id=\"o" << indices[i]
            << "\", shape=ellipse, style=filled, fillcolor=\"#9be39b\", label=\"" << label << "\"];\n";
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

std::string review_index(const std::vector<ReviewEntry>& entries) {
  std::ostringstream out;
  std::size_t units = 0, warnings = 0, errors = 0;
  for (const auto& entry : entries) {
    units += entry.units;
    warnings += entry.warnings;
    errors += entry.errors;
  }
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>FOON review</title>\n"
      << "<style>body{font:15px/1.45 system-ui,sans-serif;margin:1rem 1.5rem}table{border-collapse:collapse}"
      << "td,th{padding:.2rem .8rem;border-bottom:1px solid #ddd;text-align:left}td.n{text-align:right}</style>\n"
      << "</head>\n<body>\n<h1>FOON review</h1>\n<p>" << counted(entries.size(), "video") << ", "
      << counted(units, "unit") << ", " << counted(warnings, "warning") << ", " << counted(errors, "error")
      << ".</p>\n<table>\n"
      << "<tr><th>video</th><th>units</th><th>warnings</th><th>errors</th></tr>\n";
  for (const auto& entry : entries) {
    out << "<tr><td><a href=\"" << html_escape(entry.page) << "\">" << html_escape(entry.title)
        << "</a></td><td class=\"n\">" << entry.units << "</td><td class=\"n\">" << entry.warnings
        << "</td><td class=\"n\">" << entry.errors << "</td></tr>\n";
  }
  out << "</table>\n</body>\n</html>\n";
  return out.str();
}

std::string review_page(const std::optional<Annotation>& annotation, const std::vector<Diagnostic>& diagnostics,
                        const std::string& file, const DrawSvg& draw) {
  std::ostringstream out;
  const std::string title = annotation ? (annotation->title.empty() ? annotation->video_id : annotation->title) : file;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(title)
      << " \u2014 FOON review</title>\n<style>" << style << "</style>\n</head>\n<body>\n<main>\n<h1>"
      << html_escape(title) << "</h1>\n<p>" << html_escape(file);
  if (!annotation) {
    out << ": not valid, so not drawn. Its problems:</p>\n<ul class=\"problems\">\n";
    for (const auto& d : diagnostics) {
      out << "<li class=\"" << severity_name(d.severity) << "\">line " << d.line << ": " << html_escape(d.message)
          << "</li>\n";
    }
    return out.str() + "</ul>\n</main>\n</body>\n</html>\n";
  }
  const Layout layout = layout_of(*annotation);
  const Json data = page_data(*annotation, layout, diagnostics);
  const std::string source = annotation->sources.empty() ? "" : annotation->sources.front();
  const auto source_link = safe_link(source);
  out << (source.empty() ? "" : ", video ");
  if (source_link) {
    out << "<a href=\"" << html_escape(*source_link) << "\">" << html_escape(source) << "</a>";
  } else {
    out << html_escape(source);
  }
  out << ": " << counted(annotation->units.size(), "unit") << ", " << counted(diagnostics.size(), "problem")
      << ".</p>\n";
  if (source_link && is_video_file(*source_link)) {
    out << "<video id=\"player\" controls preload=\"metadata\" src=\"" << html_escape(*source_link) << "\"></video>\n";
  }
  out << "<figure aria-label=\"the video's subgraph\">\n" << draw(review_dot(*annotation)) << "</figure>\n";
  std::map<std::string, std::string> label_of;  // object id -> label, for the steps' text
  for (const auto& object : data["objects"]) label_of[object["id"].get<std::string>()] = object["label"];
  out << "<h2>Steps</h2>\n<ol class=\"steps\">\n";
  for (const auto& unit : data["units"]) {
    std::vector<std::string> ins, outs;
    for (const auto& id : unit["inputs"]) ins.push_back(id.get<std::string>());
    for (const auto& id : unit["outputs"]) outs.push_back(id.get<std::string>());
    std::vector<std::string> in_labels, out_labels;
    for (const auto& id : ins) in_labels.push_back(html_escape(label_of.at(id)));
    for (const auto& id : outs) out_labels.push_back(html_escape(label_of.at(id)));
    const std::string id = unit["id"];
    // Anchors for a task tree page: by the YAML line, and by the line in the subgraph's text.
    out << "<li id=\"step-" << id << "\"><span id=\"line-" << unit["line"].get<std::size_t>()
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
  out << "</ol>\n<h2>Problems</h2>\n<ul class=\"problems\">\n";
  for (const auto& problem : data["problems"]) {
    const std::string target = problem["target"];
    out << "<li class=\"" << problem["severity"].get<std::string>() << "\" data-target=\"" << target << "\">line "
        << problem["line"].get<std::size_t>() << ": " << html_escape(problem["message"].get<std::string>())
        << "</li>\n";
  }
  if (data["problems"].empty()) out << "<li>none</li>\n";
  out << "</ul>\n</main>\n<aside id=\"details\" aria-live=\"polite\"><p>Click a node, or reach one with Tab, to see "
         "its label, states, the units that make and use it, and its YAML line.</p>\n<p class=\"legend\">"
         "<span style=\"background:#9be39b;border-radius:50%\">object</span> an object in its states, "
         "<span style=\"background:#f28b82\">motion</span> a unit's motion and times, "
         "<span style=\"border:2px dashed #d97706\">node</span> one with a problem.</p></aside>\n";
  out << "<script type=\"application/json\" id=\"review-data\">"
      << json_for_script(data.dump(-1, ' ', false, Json::error_handler_t::replace)) << "</script>\n";
  out << "<script>" << script << "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace foon::annotate
