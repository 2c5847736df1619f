// Reads an annotation YAML file node by node, so that every problem is reported with the
// line and column of the value concerned, and reading goes on after each.

#include <map>
#include <set>
#include <tuple>

#include "foon/annotation/annotation.h"
#include "foon/annotation/draft_marks.h"
#include "foon/annotation/yaml_values.h"
#include "foon/formats/label_rule.h"
#include "foon/formats/yaml_tree.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

const std::vector<std::string> top_keys = {"video", "units"};
const std::vector<std::string> video_keys = {"id", "title", "source", "notes", "draft"};
const std::vector<std::string> unit_keys = {"motion", "start",   "end",   "actor", "success_rate",
                                            "inputs", "outputs", "notes", "todo"};
const std::vector<std::string> object_keys = {"object", "in_motion", "goal", "states"};
/// Relations to one other object: a list after them is a mistake. Other states may take a
/// list of ingredients ({greased: [butter]}), as FOON text allows.
const std::set<std::string> relation_words = {"in",   "on",     "with", "under",     "attached to", "below",
                                              "over", "inside", "from", "on top of", "next to"};

class Reader : YamlValues {
 public:
  Reader(const std::string& file, const KnownLabels& known)
      : YamlValues(file),
        known_(known),
        file_key_(known.empty() ? file : KnownLabels::file_key(file)),
        checking_(known.used_besides(file_key_)) {}

  AnnotationResult read(std::string_view text) {
    auto parsed = parse_yaml(text);
    if (const auto* problem = std::get_if<YamlError>(&parsed)) {
      diagnostics().push_back({file(), problem->line, problem->column, Severity::error, problem->sentence()});
      return {std::nullopt, std::move(diagnostics())};
    }
    const YamlNode& document = std::get<YamlNode>(parsed);
    Annotation annotation;
    annotation.file = file();
    if (!document.is_map()) {
      error(document, "an annotation is a map with the keys 'video' and 'units'");
      return {std::nullopt, std::move(diagnostics())};
    }
    const auto keys = check_keys(document, top_keys, "the annotation");
    if (keys.count("video")) {
      read_video(keys.at("video"), annotation);
    } else {
      error(document, "missing 'video' (with its 'id')");
    }
    if (keys.count("units")) {
      read_units(keys.at("units"), annotation);
    } else {
      error(document, "missing 'units', the functional units of the video");
    }
    report_unknown_labels();
    check_draft_marks(*this, annotation);
    if (count_errors(diagnostics()) > 0) return {std::nullopt, std::move(diagnostics())};
    // A draft's states are a first guess, incomplete by design: they are compared once it is
    // complete (its summary says what it lacks: draft_marks.h).
    if (!annotation.draft) {
      const auto warnings = check_sequence(annotation, file());
      diagnostics().insert(diagnostics().end(), warnings.begin(), warnings.end());
    }
    return {std::move(annotation), std::move(diagnostics())};
  }

 private:
  /// 'notes': each becomes a comment line of the subgraph, where a tab may stand.
  std::vector<std::string> notes(const YamlNode& node) {
    auto kept = texts(node, "each note", "'notes' (a text or a list of texts)", /*tabs_allowed=*/true);
    for (auto& note : kept) note = std::string(trim(note));
    return kept;
  }

  void read_video(const YamlNode& node, Annotation& annotation) {
    if (!node.is_map()) {
      error(node, "'video' must be a map with 'id', and maybe 'title' and 'source'");
      return;
    }
    const auto keys = check_keys(node, video_keys, "'video'");
    if (!keys.count("id")) {
      error(node, "missing 'id' in 'video' (letters, digits, '-' and '_'; it names the output file)");
    } else if (auto id = text(keys.at("id"), "'id'")) {
      if (id->find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") !=
          std::string::npos) {
        error(keys.at("id"), "the video id '" + *id + "' may hold only letters, digits, '-' and '_'");
      } else {
        annotation.video_id = *id;
        annotation.video_id_line = keys.at("id").line;
        annotation.video_id_column = keys.at("id").column;
      }
    }
    if (keys.count("title")) annotation.title = text(keys.at("title"), "'title'").value_or("");
    if (keys.count("notes")) annotation.notes = notes(keys.at("notes"));
    if (keys.count("draft")) read_draft_flag(*this, keys.at("draft"), annotation);
    if (keys.count("source")) {
      annotation.sources = texts(keys.at("source"), "each source", "'source' (a string or a list of strings)");
    }
  }

  void read_units(const YamlNode& node, Annotation& annotation) {
    if (!node.is_sequence() || node.size() == 0) {
      error(node, "'units' must be a list of functional units");
      return;
    }
    for (const auto& item : node.items) {
      if (auto unit = read_unit(item)) annotation.units.push_back(std::move(*unit));
    }
  }

  Time read_time(const YamlNode& node, const char* which) {
    Time time;
    time.line = node.line;
    time.column = node.column;
    if (!node.is_scalar()) {
      error(node, std::string("'") + which + "' must be a time, not " + describe_kind(node));
      return time;
    }
    const std::string written = node.scalar;
    if (to_lower(written) == "assumed") return time;
    const auto seconds = parse_time(written);
    if (!seconds) {
      error(node, "malformed time '" + written +
                      "'; write m:ss, mm:ss or h:mm:ss (each with an optional .fff), "
                      "a number of seconds, or assumed");
      return time;
    }
    time.text = written;
    time.seconds = *seconds;
    return time;
  }

  std::optional<AnnotatedUnit> read_unit(const YamlNode& node) {
    if (!node.is_map()) {
      error(node, "a functional unit must be a map with 'motion', 'inputs' and 'outputs'");
      return std::nullopt;
    }
    const std::size_t errors_before = count_errors(diagnostics());
    AnnotatedUnit unit;
    unit.line = node.line;
    unit.column = node.column;
    const auto keys = check_keys(node, unit_keys, "a unit");
    if (!keys.count("motion")) {
      error(node, "missing 'motion' in this unit");
    } else {
      unit.motion = text(keys.at("motion"), "'motion'").value_or("");
      if (unit.motion.size() > 1 && unit.motion.back() == '*') {
        unit.composite = true;
        unit.motion.pop_back();
      }
      if (!unit.motion.empty()) check_vocabulary(VocabularyKind::motion, unit.motion, keys.at("motion"));
    }
    if (keys.count("notes")) unit.notes = notes(keys.at("notes"));
    if (keys.count("todo")) read_todo(*this, keys.at("todo"), unit);
    if (keys.count("start")) unit.start = read_time(keys.at("start"), "start");
    if (keys.count("end")) unit.end = read_time(keys.at("end"), "end");
    if (!unit.start.assumed() && !unit.end.assumed() && unit.end.seconds < unit.start.seconds) {
      error(keys.at("end"), "the unit ends (" + unit.end.text + ") before it starts (" + unit.start.text + ")");
    }
    if (keys.count("actor")) {
      const auto actor = text(keys.at("actor"), "'actor'");
      if (actor && *actor != "robot" && *actor != "human") {
        error(keys.at("actor"), "'actor' must be robot or human, not '" + *actor + "'");
      } else if (actor) {
        unit.actor = *actor;
      }
    }
    if (keys.count("success_rate")) {
      const auto& rate = keys.at("success_rate");
      char* end = nullptr;
      const std::string written = rate.is_scalar() ? rate.scalar : "";
      const double value = std::strtod(written.c_str(), &end);
      if (!rate.is_scalar() || written.empty() || *end != '\0' || value < 0 || value > 1) {
        error(rate, "'success_rate' must be a number from 0 to 1, not " + describe_kind(rate));
      } else {
        unit.success_rate = written;
      }
    }
    if (!unit.success_rate.empty() && unit.actor.empty()) {
      error(keys.at("success_rate"), "'success_rate' goes with 'actor' (robot or human), as in weighted FOONs");
    }
    for (const char* side : {"inputs", "outputs"}) {
      auto& objects = std::string(side) == "inputs" ? unit.inputs : unit.outputs;
      if (!keys.count(side)) {
        error(node, std::string("missing '") + side + "' in this unit (at least one object)");
        continue;
      }
      const auto& list = keys.at(side);
      if (!list.is_sequence() || list.size() == 0) {
        error(list, std::string("'") + side + "' must be a list of at least one object");
        continue;
      }
      for (const auto& item : list.items) {
        if (auto object = read_object(item)) objects.push_back(std::move(*object));
      }
    }
    if (count_errors(diagnostics()) > errors_before) return std::nullopt;
    return unit;
  }

  std::optional<AnnotatedObject> read_object(const YamlNode& node) {
    if (!node.is_map()) {
      error(node, "an object must be a map with 'object' (its label), and maybe 'states', 'in_motion', 'goal'");
      return std::nullopt;
    }
    AnnotatedObject object;
    object.line = node.line;
    object.column = node.column;
    object.node.line = object.line;
    object.node.motion_flag = 0;
    const auto keys = check_keys(node, object_keys, "an object");
    if (!keys.count("object")) {
      error(node, "missing 'object', the object's label");
    } else if (auto label = text(keys.at("object"), "'object'")) {
      object.node.label = *label;
      check_vocabulary(VocabularyKind::object, *label, keys.at("object"));
    }
    if (keys.count("in_motion"))
      object.node.motion_flag = flag(keys.at("in_motion"), "'in_motion'").value_or(false) ? 1 : 0;
    if (keys.count("goal") && flag(keys.at("goal"), "'goal'").value_or(false)) object.node.marker = "!";
    if (keys.count("states")) {
      const auto& states = keys.at("states");
      if (!states.is_sequence()) {
        error(states, "'states' must be a list: plain states, or one-key maps of a relation and its object");
      } else {
        for (const auto& state : states.items) read_state(state, object.node);
      }
    }
    return object;
  }

  void read_state(const YamlNode& node, ObjectNode& object) {
    State state;
    state.line = node.line;
    if (node.is_scalar()) {
      if (!fits_a_field(node, "a state")) return;
      if (trim(node.scalar).empty()) {
        error(node, "a state must be a word or words, not blank");
        return;
      }
      state.label = node.scalar;
      check_vocabulary(VocabularyKind::state, state.label, node);
      object.states.push_back(std::move(state));
      return;
    }
    if (!node.is_map()) {
      error(node, "a state is a word, or a one-key map of a relation and its object ({on: cutting board})");
      return;
    }
    if (node.size() != 1) {
      error(node,
            "a state map holds one relation, not " + std::to_string(node.size()) + "; write each as its own state");
      return;
    }
    const auto& pair = node.pairs.front();
    if (!pair.first.is_scalar() || trim(pair.first.scalar).empty()) {
      error(pair.first, "a relation must be a word");
      return;
    }
    if (!fits_a_field(pair.first, "a relation")) return;
    state.label = pair.first.scalar;
    const YamlNode& value = pair.second;
    const bool relation = relation_words.count(state.label) > 0;
    if (value.is_map()) {
      // The long forms, for what FOON text allows but the short forms keep apart:
      // {on: {ingredients: [..]}} and {contains: {object: x}}.
      if (value.size() == 1 && value.pairs.front().first.is_scalar() &&
          value.pairs.front().first.scalar == "ingredients") {
        if (!read_ingredients(value.pairs.front().second, state)) return;
      } else if (value.size() == 1 && value.pairs.front().first.is_scalar() &&
                 value.pairs.front().first.scalar == "object") {
        const auto related = name_or_blank(value.pairs.front().second, "the object of '" + state.label + "'");
        if (!related) return;
        if (!trim(*related).empty()) state.related_object = *related;
      } else {
        error(value, "the value of '" + state.label +
                         "' must be an object, a list of ingredients, "
                         "{object: x} or {ingredients: [..]}");
        return;
      }
    } else if (value.is_sequence()) {
      if (relation) {
        error(value, "the relation '" + state.label + "' takes one object, not a list");
        return;
      }
      if (!read_ingredients(value, state)) return;
    } else {
      if (state.label == "contains") {
        error(value, "'contains' takes the list of ingredients ({contains: [salt, pepper]})");
        return;
      }
      const auto related = name_or_blank(value, "the object of '" + state.label + "'");
      if (!related) return;
      if (!trim(*related).empty()) {
        state.related_object = *related;
        check_vocabulary(VocabularyKind::object, *related, value);
      }
    }
    check_vocabulary(VocabularyKind::state, state.label, pair.first);
    object.states.push_back(std::move(state));
  }

  bool read_ingredients(const YamlNode& list, State& state) {
    if (!list.is_sequence()) {
      error(list, "'ingredients' must be a list");
      return false;
    }
    std::vector<std::string> ingredients;
    for (const auto& item : list.items) {
      const auto ingredient = name_or_blank(item, "an ingredient");
      if (ingredient && !trim(*ingredient).empty()) {
        ingredients.push_back(*ingredient);
        check_vocabulary(VocabularyKind::object, *ingredient, item);
      }
    }
    state.ingredients = std::move(ingredients);
    return true;
  }

  /// A label the rest of the corpus does not use is remembered at its first use; reported
  /// once, at the end (report_unknown_labels).
  void check_vocabulary(VocabularyKind kind, const std::string& label, const YamlNode& node) {
    if (!checking_ || known_.uses_besides(kind, label, file_key_) > 0) return;
    if (unknown_.try_emplace({kind, label}, node).second) unknown_order_.emplace_back(kind, label);
  }

  /// A label near known ones is a warning naming them (at most three: KnownLabels::nearest);
  /// those near none are new labels, one note for them all.
  void report_unknown_labels() {
    // In the order of their first uses in the file, as an editor lists them.
    std::stable_sort(unknown_order_.begin(), unknown_order_.end(), [&](const auto& a, const auto& b) {
      const YamlNode &x = unknown_.at(a), &y = unknown_.at(b);
      return std::tie(x.line, x.column) < std::tie(y.line, y.column);
    });
    const std::string not_used = known_.counted() ? "not used " + known_.where() : "not " + known_.where();
    std::vector<std::string> new_labels;  // near no known label: one note for them all
    const YamlNode* first_new = nullptr;
    for (const auto& key : unknown_order_) {
      const auto& [kind, label] = key;
      const auto nearest = known_.nearest(kind, label, file_key_, 3);
      if (nearest.empty()) {
        if (!first_new) first_new = &unknown_.at(key);
        new_labels.push_back(vocabulary_kind_name(kind) + " '" + label + "'");
        continue;
      }
      std::vector<std::string> names;
      for (const auto& [name, uses] : nearest) {
        names.push_back("'" + name + "'" +
                        (known_.counted() ? " (" + std::to_string(uses) + (uses == 1 ? " use)" : " uses)") : ""));
      }
      std::string choices = names.back();
      if (names.size() > 1) {
        names.pop_back();
        choices = join(names, ", ") + " or " + choices;
      }
      report(unknown_.at(key), Severity::warning, "'" + label + "' is " + not_used + "; did you mean " + choices + "?");
    }
    if (!first_new) return;
    constexpr std::size_t most_named = 6;
    const std::size_t count = new_labels.size();
    if (count > most_named) {
      new_labels.resize(most_named);
      new_labels.push_back("and " + std::to_string(count - most_named) + " more");
    }
    report(*first_new, Severity::note,
           (count == 1 ? std::string("a new label, ") : std::to_string(count) + " new labels, ") + not_used + ": " +
               join(new_labels, ", "));
  }

  const KnownLabels& known_;
  std::string file_key_;  ///< the file as the known labels name it, so that its own uses are not counted
  bool checking_;         ///< whether other files used any label: else there is nothing to check against
  std::map<std::pair<VocabularyKind, std::string>, YamlNode> unknown_;  ///< each at its first use
  std::vector<std::pair<VocabularyKind, std::string>> unknown_order_;
};

}  // namespace

AnnotationResult read_annotation(std::string_view text, const std::string& file, const KnownLabels& known) {
  return Reader(file, known).read(text);
}

}  // namespace foon::annotate
