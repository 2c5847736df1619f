#include <algorithm>
#include <sstream>
#include <vector>

#include "foon/core/demonstration.h"
#include "foon/formats/label_check.h"
#include "foon/formats/writers.h"
#include "foon/util/text_util.h"

namespace foon {

std::string dot_escape(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

namespace {

bool is_assumed(std::string_view field) {
  return to_lower(trim(field)).rfind("assume", 0) == 0;
}

}  // namespace

std::string state_text(const State& state) {
  std::string text = state.label;
  if (state.related_object) text += " [" + *state.related_object + "]";
  if (state.ingredients) text += " {" + join(*state.ingredients, ", ") + "}";
  return text;
}

std::string describe(const ObjectNode& object) {
  std::vector<std::string> parts;
  for (const auto& state : object.states) {
    if (state.ingredients) {
      parts.push_back(state.label + " " + join(*state.ingredients, ", "));
    } else if (state.related_object) {
      parts.push_back(state.label + " " + *state.related_object);
    } else {
      parts.push_back(state.label);
    }
  }
  return parts.empty() ? object.label : object.label + " (" + join(parts, ", ") + ")";
}

std::pair<std::string, std::string> motion_start_and_end(const MotionNode& motion) {
  const auto& fields = motion.time_fields;
  if (fields.size() == 2) return {fields[0], fields[1]};
  if (fields.size() != 1) return {"Assumed", "Assumed"};
  std::string inside = fields[0];
  if (!inside.empty() && inside.front() == '<') inside.erase(0, 1);
  if (!inside.empty() && inside.back() == '>') inside.pop_back();
  auto cut = inside.find(',');
  if (cut == std::string::npos) cut = inside.find('-');
  if (cut == std::string::npos) return {inside, inside};
  return {inside.substr(0, cut), inside.substr(cut + 1)};
}

std::string time_range_text(const MotionNode& motion) {
  if (motion.time_fields.size() == 2) {
    if (is_assumed(motion.time_fields[0]) && is_assumed(motion.time_fields[1])) return "";
    return motion.time_fields[0] + "\u2013" + motion.time_fields[1];
  }
  if (motion.time_fields.size() == 1) {
    std::string inside = motion.time_fields[0];
    if (!inside.empty() && inside.front() == '<') inside.erase(0, 1);
    if (!inside.empty() && inside.back() == '>') inside.pop_back();
    if (is_assumed(inside)) return "";
    const auto comma = inside.find(',');
    if (comma != std::string::npos && inside.find(',', comma + 1) == std::string::npos &&
        inside.find('-') == std::string::npos) {
      inside.replace(comma, 1, "\u2013");
    }
    return inside;
  }
  return "";
}

std::string dot_wrapped(const std::string& line, std::size_t width) {
  std::string out, piece;
  for (std::size_t at = 0; at < line.size();) {
    std::size_t end = line.find(' ', at);
    end = end == std::string::npos ? line.size() : end + 1;
    const std::string word = line.substr(at, end - at);
    if (!piece.empty() && piece.size() + word.size() > width) {
      out += dot_escape(std::string(trim(piece))) + "\\n";
      piece.clear();
    }
    piece += word;
    at = end;
  }
  return out + dot_escape(piece);
}

std::string write_dot(const Foon& foon, const DotLayout& layout) {
  check_labels(foon);
  std::ostringstream out;
  out << "digraph foon {\n"
      << (layout.made_on_top ? "  rankdir=BT;\n" : "  rankdir=LR;\n")
      << "  ordering=out;\n"
         "  node [fontname=\"Helvetica\", fontsize=11];\n";
  // Nodes are drawn as they first appear unit by unit, the units in the order they were
  // seen: the motion, then its new inputs, then its new outputs; so that a drawing reads
  // as the video goes.
  const Network network = foon.network();
  std::vector<std::size_t> units(foon.unit_count());
  for (std::size_t unit = 0; unit < units.size(); ++unit) units[unit] = unit;
  units = in_seen_order(foon, std::move(units));
  std::vector<std::uint32_t> drawn(num_vertices(network), none);  // vertex -> its number in the drawing
  std::vector<Network::vertex_descriptor> order;
  const auto draw = [&](Network::vertex_descriptor v) {
    if (drawn[v] != none) return;
    drawn[v] = static_cast<std::uint32_t>(order.size());
    order.push_back(v);
  };
  for (const std::size_t unit : units) {
    const auto motion = network.motion_vertex(unit);
    draw(motion);
    for (auto [e, end] = in_edges(motion, network); e != end; ++e) draw(source(*e, network));
    for (auto [e, end] = out_edges(motion, network); e != end; ++e) draw(target(*e, network));
  }
  for (const auto v : order) {
    const NodeProperties node = network[v];
    if (node.kind == NodeKind::object) {
      const ObjectNode object = foon.object(node.index);
      std::string label = dot_wrapped(object.label);
      for (const auto& state : object.states) label += "\\n" + dot_wrapped(state_text(state));
      const bool goal = layout.goal == node.index;
      out << "  n" << drawn[v]
          << (goal ? " [id=\"goal\", shape=ellipse, style=\"filled,bold\", fillcolor=\"#ffd54f\""
                   : " [shape=ellipse, style=filled, fillcolor=\"#9be39b\"")
          << ", margin=\"0.06,0.03\", label=\"" << label << "\"];\n";
    } else {
      const MotionNode motion = foon.expand_motion(node.index);
      std::string label = dot_escape(motion.label) + (motion.composite ? "*" : "");
      const std::string time = time_range_text(motion);
      if (!time.empty()) label += "\\n" + dot_escape(time);
      out << "  n" << drawn[v] << " [shape=box, style=filled, fillcolor=\"#f28b82\", label=\"" << label << "\"];\n";
    }
  }
  // Edges unit by unit: the inputs into the motion, the motion into its outputs.
  for (const std::size_t unit : units) {
    const auto motion = network.motion_vertex(unit);
    for (auto [e, end] = in_edges(motion, network); e != end; ++e) {
      out << "  n" << drawn[source(*e, network)] << " -> n" << drawn[motion] << ";\n";
    }
    for (auto [e, end] = out_edges(motion, network); e != end; ++e) {
      out << "  n" << drawn[motion] << " -> n" << drawn[target(*e, network)] << ";\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace foon
