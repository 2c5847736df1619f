#include "foon/formats/yaml_tree.h"

#include <yaml.h>

#include <algorithm>
#include <map>
#include <optional>

#include "foon/formats/detail/json_locator.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

/// FOON inputs nest a handful of levels; deeper documents are refused early, so that
/// neither the parser nor the tree's destruction works through a pathological depth.
constexpr std::size_t max_depth = 64;

/// Aliases are expanded (the tree holds a copy where each is used), so nine aliases of
/// nine aliases of ... ("a billion laughs") would grow without bound. Without aliases a
/// node takes at least two bytes of text; a document may expand to twice that, and at
/// least to 10^5 nodes, and no further.
std::size_t node_budget(std::string_view text) {
  return std::max<std::size_t>(100'000, 4 * text.size());
}

std::size_t count_nodes(const YamlNode& node) {
  std::size_t count = 1;
  for (const auto& item : node.items) count += count_nodes(item);
  for (const auto& pair : node.pairs) count += count_nodes(pair.first) + count_nodes(pair.second);
  return count;
}

/// A node being built, and the anchor it will be known by.
struct Frame {
  YamlNode node;
  std::string anchor;
  bool has_key = false;  ///< maps: a key waits for its value
  YamlNode key;
};

void place(YamlNode& node, const yaml_mark_t& mark) {
  node.line = mark.line + 1;
  node.column = mark.column + 1;
}

bool is_null_scalar(const yaml_event_t& event) {
  if (event.data.scalar.style != YAML_PLAIN_SCALAR_STYLE) return false;
  const std::string_view text(reinterpret_cast<const char*>(event.data.scalar.value), event.data.scalar.length);
  return text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL";
}

/// The first character that no FOON file may hold (label_rule.h), found before libyaml
/// reads the text: libyaml takes U+0085, U+2028 and U+2029 for line breaks and would
/// report something else further on, and names a bad character by its last byte.
std::optional<YamlError> find_refused_character(std::string_view text) {
  const std::size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a byte order mark
  std::size_t line = 1, line_start = 0;
  for (std::size_t begin = start; begin < text.size();) {
    std::size_t end = text.find_first_of("\r\n", begin);  // a CR alone ends a line to YAML too
    if (end == std::string_view::npos) end = text.size();
    if (const auto fault = find_text_fault(text.substr(begin, end - begin))) {
      return YamlError{fault->what, line, begin - line_start + fault->offset + 1, false};
    }
    if (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') ++end;
    ++line;
    line_start = begin = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::variant<YamlNode, YamlError> parse_yaml(std::string_view text) {
  if (auto refused = find_refused_character(text)) return std::move(*refused);
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()), text.size());
  std::vector<Frame> stack;
  struct Anchored {
    YamlNode node;
    std::size_t nodes;  // in node's tree
  };
  std::map<std::string, Anchored> anchors;
  std::size_t nodes = 0;
  YamlNode document;
  bool have_document = false;
  std::variant<YamlNode, YamlError> result = YamlNode{};

  // Puts a finished node into its parent, or makes it the document.
  auto attach = [&](YamlNode node) {
    if (stack.empty()) {
      if (!have_document) document = std::move(node);
      have_document = true;
      return;
    }
    Frame& parent = stack.back();
    if (parent.node.is_sequence()) {
      parent.node.items.push_back(std::move(node));
    } else if (!parent.has_key) {
      parent.key = std::move(node);
      parent.has_key = true;
    } else {
      parent.node.pairs.push_back(YamlPair{std::move(parent.key), std::move(node)});
      parent.has_key = false;
    }
  };

  bool done = false;
  while (!done) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      YamlError error;
      error.message = parser.problem ? parser.problem : "malformed YAML";
      if (parser.context) error.message = std::string(parser.context) + ": " + error.message;
      if (parser.error == YAML_READER_ERROR) {  // bad bytes: libyaml gives an offset, not a mark
        const auto at = position_of_offset(text, parser.problem_offset);
        error.line = at.line;
        error.column = at.column;
        if (parser.problem_value >= 0)
          error.message += " (byte " + hex_byte(static_cast<unsigned char>(parser.problem_value)) + ")";
      } else {
        error.line = parser.problem_mark.line + 1;
        error.column = parser.problem_mark.column + 1;
      }
      result = error;
      break;
    }
    const auto anchor_of = [](const yaml_char_t* anchor) {
      return anchor ? std::string(reinterpret_cast<const char*>(anchor)) : std::string();
    };
    switch (event.type) {
      case YAML_SCALAR_EVENT: {
        YamlNode node;
        place(node, event.start_mark);
        if (!is_null_scalar(event)) {
          node.kind = YamlNode::Kind::scalar;
          node.scalar.assign(reinterpret_cast<const char*>(event.data.scalar.value), event.data.scalar.length);
        }
        if (event.data.scalar.anchor) anchors[anchor_of(event.data.scalar.anchor)] = {node, 1};
        ++nodes;
        attach(std::move(node));
        break;
      }
      case YAML_SEQUENCE_START_EVENT:
      case YAML_MAPPING_START_EVENT: {
        if (stack.size() >= max_depth) {
          result = YamlError{
              "nested deeper than " + std::to_string(max_depth) + " levels; no FOON input needs more than a few",
              event.start_mark.line + 1, event.start_mark.column + 1};
          done = true;
          break;
        }
        Frame frame;
        frame.node.kind = event.type == YAML_SEQUENCE_START_EVENT ? YamlNode::Kind::sequence : YamlNode::Kind::map;
        place(frame.node, event.start_mark);
        frame.anchor = anchor_of(event.type == YAML_SEQUENCE_START_EVENT ? event.data.sequence_start.anchor
                                                                         : event.data.mapping_start.anchor);
        stack.push_back(std::move(frame));
        break;
      }
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: {
        Frame frame = std::move(stack.back());
        stack.pop_back();
        if (!frame.anchor.empty()) anchors[frame.anchor] = {frame.node, count_nodes(frame.node)};
        ++nodes;
        attach(std::move(frame.node));
        break;
      }
      case YAML_ALIAS_EVENT: {
        const auto it = anchors.find(anchor_of(event.data.alias.anchor));
        if (it == anchors.end()) {
          YamlError error{"unknown alias '*" + anchor_of(event.data.alias.anchor) + "'", event.start_mark.line + 1,
                          event.start_mark.column + 1};
          result = error;
          done = true;
          break;
        }
        nodes += it->second.nodes;
        if (nodes > node_budget(text)) {
          result = YamlError{"aliases expand the document past " + std::to_string(node_budget(text)) +
                                 " nodes (is it a \"billion laughs\" bomb?)",
                             event.start_mark.line + 1, event.start_mark.column + 1};
          done = true;
          break;
        }
        YamlNode copy = it->second.node;
        place(copy, event.start_mark);  // where it is used
        attach(std::move(copy));
        break;
      }
      case YAML_DOCUMENT_START_EVENT:
        if (have_document) {  // a second annotation would be dropped without a word
          result = YamlError{"a second YAML document starts here ('---'); a file holds one", event.start_mark.line + 1,
                             event.start_mark.column + 1};
          done = true;
        }
        break;
      case YAML_STREAM_END_EVENT:
        done = true;
        break;
      default:
        break;
    }
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
  if (std::holds_alternative<YamlError>(result)) return result;
  return document;
}

}  // namespace foon
