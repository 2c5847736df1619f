// The FOON text reader's lines, each kind: an object ("O"), a state ("S"), a motion ("M"),
// with their ids and labels.

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "foon/core/demonstration.h"
#include "foon/formats/detail/text_reader.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::detail {

std::int64_t TextReader::read_id(const Fields& fields, std::size_t number, const char* kind) {
  const std::string_view digits = fields.text[0].substr(1);
  if (digits.empty()) return no_id;
  saw_ids_ = true;
  const bool numeric =
      digits.size() < 12 && std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); });
  if (!numeric) {
    error(number, 2, std::string(kind) + " id '" + std::string(digits) + "' is not a number");
    return no_id;
  }
  return std::stol(std::string(digits));
}

std::optional<std::string_view> TextReader::label_field(const Fields& fields, std::size_t number, const char* kind) {
  if (fields.size() >= 2 && !trim(fields.text[1]).empty()) return fields.text[1];
  error(number, fields.size() < 2 ? fields.column[0] + fields.text[0].size() : fields.column[1],
        std::string(kind) + " line has no label");
  return std::nullopt;
}

void TextReader::read_object(const Fields& fields, std::size_t number) {
  start_unit_if_needed(number);
  finish_node();
  node_.clear();
  has_node_ = true;
  NodeRecord& object = node_.node;
  draft_.node_lines.push_back(static_cast<std::uint32_t>(number));
  object.id = read_id(fields, number, "object");
  const auto label = label_field(fields, number, "object");
  object.label = intern(label ? *label : std::string_view());
  if (fields.size() >= 3) {
    saw_flags_or_times_ = true;
    const std::string_view flag = fields.text[2];
    if (flag == "0" || flag == "1") {
      object.motion_flag = flag[0] - '0';
    } else if (!flag.empty() && flag.size() < 6 && flag.find_first_not_of("0123456789") == std::string::npos &&
               std::stoi(std::string(flag)) <= 1) {
      object.motion_flag = flag.back() - '0';
      warn(number, fields.column[2],
           "the motion identifier '" + std::string(flag) + "' is read as " + std::string(1, flag.back()));
    } else {
      error(number, fields.column[2], "the motion identifier must be 0 or 1, not '" + std::string(flag) + "'");
    }
  }
  if (fields.size() >= 4 && !fields.text[3].empty()) object.marker = intern(fields.text[3]);
  if (fields.size() > 4) {
    error(number, fields.column[4],
          "object line has " + std::to_string(fields.size()) + " fields; expected at most 4 (O, label, flag, marker)");
  }
}

void TextReader::read_state(const Fields& fields, std::size_t number) {
  StateRecord state;
  state.id = read_id(fields, number, "state");
  if (!has_node_) {
    error(number, 1,
          has_motion_ && unit_started_ ? "state line after the motion line belongs to no object"
                                       : "state line before any object");
    return;
  }
  const auto label = label_field(fields, number, "state");
  if (!label) return;
  state.label = intern(*label);
  if (fields.size() >= 3) {
    const std::string_view extra = fields.text[2];
    const std::size_t column = fields.column[2];
    if (extra.empty()) {
      error(number, column, "a state's third field is empty");
      return;
    }
    if (extra.front() == '[') {
      if (extra.back() != ']' || extra.size() < 2) {
        error(number, column, "unclosed '[' in related object '" + std::string(extra) + "'");
        return;
      }
      const std::string_view related = extra.substr(1, extra.size() - 2);
      if (trim(related).empty()) {  // "on\t[]" (0005): no object, and no empty label
        warn(number, column, "empty related object '" + std::string(extra) + "' is not kept");
      } else {
        state.related = intern(related);
      }
    } else if (extra.front() == '{') {
      if (extra.back() != '}' || extra.size() < 2) {
        error(number, column, "unclosed '{' in ingredients '" + std::string(extra) + "'");
        return;
      }
      const std::string_view inside = extra.substr(1, extra.size() - 2);
      state.ingredients_begin = static_cast<std::uint32_t>(node_.ingredients.size());
      if (!inside.empty()) {
        std::size_t start = 0;
        while (true) {  // split on ',', nothing trimmed (" peanut butter" stays as written)
          const auto comma = inside.find(',', start);
          const std::string_view ingredient =
              inside.substr(start, comma == std::string_view::npos ? comma : comma - start);
          if (trim(ingredient).empty()) {  // "{salt,,pepper}", "{...,whipped cream,}" (0071, 0083)
            warn(number, column + 1 + start, "empty ingredient in '" + std::string(extra) + "' is not kept");
          } else {
            node_.ingredients.push_back(intern(ingredient));
          }
          if (comma == std::string_view::npos) break;
          start = comma + 1;
        }
      }
      state.ingredient_count = static_cast<std::uint32_t>(node_.ingredients.size() - state.ingredients_begin);
    } else {
      error(number, column,
            "a state's third field must be [related object] or {ingredients}, not '" + std::string(extra) + "'");
      return;
    }
  }
  if (fields.size() > 3) {
    error(number, fields.column[3], "state line has " + std::to_string(fields.size()) + " fields; expected at most 3");
  }
  node_.states.push_back(state);
  draft_.state_lines.push_back(static_cast<std::uint32_t>(number));
}

void TextReader::read_motion(const Fields& fields, std::size_t number) {
  start_unit_if_needed(number);
  finish_node();
  if (has_motion_) {
    // A '//' is missing (0032). Read as two units, nothing lost: the objects between the
    // motions are the outputs of the first and the inputs of the second. (The lab's
    // merge keeps only the second motion, with every object before it as an input.)
    warn(number, 1,
         "second motion line in one functional unit (the first is on line " + std::to_string(motion_line_) +
             "); a '//' is probably missing: read as two units, the objects between the motions being the "
             "outputs of the first and the inputs of the second");
    carry_nodes(draft_.input_count);
    finish_unit();
    start_unit_if_needed(number);
  }
  has_motion_ = true;
  motion_line_ = number;
  draft_.input_count = static_cast<std::uint32_t>(draft_.nodes.size());
  MotionRecord& motion = draft_.motion;
  draft_.motion_line = static_cast<std::uint32_t>(number);
  motion.id = read_id(fields, number, "motion");
  std::string_view label;
  if (const auto field = label_field(fields, number, "motion")) {
    label = *field;
    if (label.size() > 1 && label.back() == '*') {
      motion.composite = 1;
      label.remove_suffix(1);
      saw_flags_or_times_ = true;  // the assignment's files have no '*' either
    }
  }
  motion.label = intern(label);
  std::size_t next = 2;
  if (fields.size() > 2) {
    saw_flags_or_times_ = true;
    const std::string_view first = fields.text[2];
    if (!first.empty() && first.front() == '<') {
      if (first.back() != '>') {
        warn(number, fields.column[2], "motion time '" + std::string(first) + "' has no closing '>'");
      }
      motion.times[0] = intern(first);
      motion.time_count = 1;
      next = 3;
    } else if (fields.size() == 3) {
      motion.times[0] = intern(first);
      motion.time_count = 1;
      next = 3;
    } else {
      motion.times[0] = intern(first);
      motion.times[1] = intern(fields.text[3]);
      motion.time_count = 2;
      next = 4;
    }
  }
  if (fields.size() > next) read_actor_and_rate(fields, next, number, motion);
}

void TextReader::read_actor_and_rate(const Fields& fields, std::size_t at, std::size_t number, MotionRecord& motion) {
  const std::string_view actor = fields.text[at];
  motion.actor = actor.empty() ? no_label : intern(actor);
  if (actor != "robot" && actor != "human") {
    error(number, fields.column[at], "the actor must be 'robot' or 'human', not '" + std::string(actor) + "'");
  }
  if (fields.size() > at + 1) {
    const std::string rate_text(fields.text[at + 1]);
    if (!rate_text.empty()) motion.success_rate = intern(rate_text);
    char* end = nullptr;
    const double rate = std::strtod(rate_text.c_str(), &end);
    if (end == rate_text.c_str() || *end != '\0' || rate < 0 || rate > 1) {
      error(number, fields.column[at + 1], "the success rate must be a number from 0 to 1, not '" + rate_text + "'");
    }
  }
  if (fields.size() > at + 2) {
    error(number, fields.column[at + 2], "motion line has more fields than times, actor and success rate");
  }
}

}  // namespace foon::detail
