#include "tests/support/string_keys.h"

#include <algorithm>
#include <cctype>

#include "foon/util/text_util.h"

namespace foon::reference {

namespace {

// Separators that never occur in FOON text: unit, record and group separators.
constexpr char field_separator = '\x1f';
constexpr char item_separator = '\x1e';
constexpr char group_separator = '\x1d';

/// Buffers reused from key to key, so that building a key allocates only while they grow:
/// keys are built for every object read, and this is the reader's hot path.
struct Scratch {
  std::vector<std::string> parts;
  std::vector<std::size_t> order;
  std::vector<std::string_view> words;
};
thread_local Scratch object_scratch;
thread_local Scratch unit_scratch;

std::string_view lower_rtrim_view(std::string_view text, std::string& buffer) {
  buffer.assign(rtrim(text));
  for (char& c : buffer) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return buffer;
}

/// Appends the words sorted, each followed by item_separator.
void append_sorted(std::string& out, std::vector<std::string_view>& words) {
  std::sort(words.begin(), words.end());
  for (const auto word : words) {
    out += word;
    out += item_separator;
  }
}

void append_sorted_ingredients(std::string& out, const std::vector<std::string>& ingredients, Scratch& scratch) {
  scratch.words.assign(ingredients.begin(), ingredients.end());
  append_sorted(out, scratch.words);
}

/// Appends parts[0..count) in sorted order, each followed by item_separator.
void append_sorted_parts(std::string& out, Scratch& scratch, std::size_t count) {
  scratch.order.resize(count);
  for (std::size_t i = 0; i < count; ++i) scratch.order[i] = i;
  std::sort(scratch.order.begin(), scratch.order.end(),
            [&](std::size_t a, std::size_t b) { return scratch.parts[a] < scratch.parts[b]; });
  for (const auto i : scratch.order) {
    out += scratch.parts[i];
    out += item_separator;
  }
}

/// Makes parts hold at least count strings (their buffers are kept for the next key).
void reserve_parts(Scratch& scratch, std::size_t count) {
  if (scratch.parts.size() < count) scratch.parts.resize(count);
}

void append_assignment_key(std::string& out, const ObjectNode& object) {
  Scratch& scratch = object_scratch;
  reserve_parts(scratch, object.states.size() + 1);
  std::string& label = scratch.parts[object.states.size()];
  out += lower_rtrim_view(object.label, label);
  out += group_separator;
  std::size_t plain = 0;
  for (const auto& state : object.states) {
    if (state.is_plain()) lower_rtrim_view(state.label, scratch.parts[plain++]);
  }
  append_sorted_parts(out, scratch, plain);
  out += group_separator;
  const AssignmentExtras extras = assignment_extras(object);
  if (extras.ingredients) append_sorted_ingredients(out, *extras.ingredients, scratch);
  out += group_separator;
  if (extras.container) {
    out += '[';
    out += *extras.container;
  }
}

void append_object_key(std::string& out, const ObjectNode& object, ObjectModel model) {
  if (model == ObjectModel::assignment) {
    append_assignment_key(out, object);
    return;
  }
  out += object.label;
  if (model == ObjectModel::level1) return;
  Scratch& scratch = object_scratch;
  reserve_parts(scratch, object.states.size());
  for (std::size_t i = 0; i < object.states.size(); ++i) {
    const State& state = object.states[i];
    std::string& part = scratch.parts[i];
    part.assign(state.label);
    if (state.related_object) {
      part += field_separator;
      part += '[';
      part += *state.related_object;
    }
    if (state.ingredients && model == ObjectModel::level3) {
      part += field_separator;
      part += '{';
      append_sorted_ingredients(part, *state.ingredients, scratch);
    }
  }
  out += group_separator;
  append_sorted_parts(out, scratch, object.states.size());
}

}  // namespace

std::string object_key(const AssignmentObject& object) {
  return object_key(from_assignment_object(object), ObjectModel::assignment);
}

std::string object_key(const ObjectNode& object, ObjectModel model) {
  std::string key;
  append_object_key(key, object, model);
  return key;
}

namespace {

void append_unit_key(const FunctionalUnit& unit, ObjectModel model, std::string& out) {
  Scratch& scratch = unit_scratch;
  std::string motion_buffer;
  out += model == ObjectModel::assignment ? lower_rtrim_view(unit.motion.label, motion_buffer)
                                          : std::string_view(unit.motion.label);
  for (const auto* side : {&unit.inputs, &unit.outputs}) {
    out += '\t';
    reserve_parts(scratch, side->size());
    for (std::size_t i = 0; i < side->size(); ++i) {
      scratch.parts[i].clear();
      append_object_key(scratch.parts[i], (*side)[i], model);
    }
    // Sorted, each distinct key once: order and repetition do not matter.
    scratch.order.resize(side->size());
    for (std::size_t i = 0; i < side->size(); ++i) scratch.order[i] = i;
    std::sort(scratch.order.begin(), scratch.order.end(),
              [&](std::size_t a, std::size_t b) { return scratch.parts[a] < scratch.parts[b]; });
    const std::string* previous = nullptr;
    for (const auto i : scratch.order) {
      if (previous && *previous == scratch.parts[i]) continue;
      previous = &scratch.parts[i];
      out += scratch.parts[i];
      out += '\n';  // objects never hold a newline
    }
  }
}

}  // namespace

std::string unit_key(const FunctionalUnit& unit, ObjectModel model) {
  std::string key;
  append_unit_key(unit, model, key);
  return key;
}

}  // namespace foon::reference
