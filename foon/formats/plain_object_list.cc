#include "foon/formats/detail/plain_object_list.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "foon/formats/label_rule.h"

namespace foon::detail {

namespace {

/// A cursor over the text; every read returns false where the text is not plain.
class Plain {
 public:
  explicit Plain(std::string_view text) : text_(text) {}

  void skip_blanks() {  // JSON's four
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r')) {
      if (text_[at_] == '\n') {
        ++line_;
        line_start_ = at_ + 1;
      }
      ++at_;
    }
  }
  /// The 1-based line and column of what comes next (a plain list is ASCII: a byte a column).
  std::pair<std::size_t, std::size_t> position() {
    skip_blanks();
    return {line_, at_ - line_start_ + 1};
  }
  bool take(char c) {
    skip_blanks();
    if (at_ >= text_.size() || text_[at_] != c) return false;
    ++at_;
    return true;
  }
  bool next_is(char c) {
    skip_blanks();
    return at_ < text_.size() && text_[at_] == c;
  }
  bool word(std::string_view w) {
    skip_blanks();
    if (text_.substr(at_, w.size()) != w) return false;
    at_ += w.size();
    return true;
  }
  bool at_end() {
    skip_blanks();
    return at_ == text_.size();
  }
  /// A string of printable ASCII, no escape, no field fault (label_rule.h).
  bool string(std::string_view& value) {
    if (!take('"')) return false;
    const std::size_t begin = at_;
    while (at_ < text_.size() && text_[at_] != '"') {
      const auto c = static_cast<unsigned char>(text_[at_]);
      if (c < 0x20 || c > 0x7E || c == '\\') return false;
      ++at_;
    }
    if (at_ >= text_.size()) return false;
    value = text_.substr(begin, at_ - begin);
    ++at_;
    return !field_fault(value);
  }
  /// A list of such strings, each spelled as given.
  template <typename Spell>
  bool strings(std::vector<std::string>& into, Spell spell) {
    if (!take('[')) return false;
    if (take(']')) return true;
    do {
      std::string_view value;
      if (!string(value)) return false;
      into.push_back(spell(value));
    } while (take(','));
    return take(']');
  }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1, line_start_ = 0;  // strings are one line: only blanks count lines
};

/// One {"label", "states", "ingredients", "container"} (and "any" in a goals file).
bool entry(Plain& in, bool goals, ListedGoal& out) {
  if (!in.take('{')) return false;
  bool label = false, states = false, ingredients = false, container = false, any = false;
  if (in.next_is('}')) return false;  // no label: the full reader says so
  do {
    std::string_view key;
    if (!in.string(key) || !in.take(':')) return false;
    if (key == "label" && !label) {
      std::string_view value;
      if (!in.string(value)) return false;
      out.object.label = kitchen_spelling(value);
      label = true;
    } else if (key == "states" && !states) {
      if (!in.strings(out.object.states, [](std::string_view s) { return kitchen_spelling(s); })) return false;
      states = true;
    } else if (key == "ingredients" && !ingredients) {
      if (!in.strings(out.object.ingredients, [](std::string_view s) { return std::string(s); })) return false;
      ingredients = true;
    } else if (key == "container" && !container) {
      if (!in.word("null")) {
        std::string_view value;
        if (!in.string(value)) return false;
        out.object.container = std::string(value);
      }
      container = true;
    } else if (goals && key == "any" && !any) {
      if (in.word("true")) {
        out.any = true;
      } else if (!in.word("false")) {
        return false;
      }
      any = true;
    } else {
      return false;  // unknown, or written twice
    }
  } while (in.take(','));
  return label && in.take('}');
}

}  // namespace

std::optional<std::vector<ListedGoal>> read_plain_object_list(std::string_view text, bool goals) {
  Plain in(text);
  std::vector<ListedGoal> entries;
  // An entry for each '{', room made once: no entry is shorter than {"label":"x"}, so a
  // text of braces in its strings does not make more room than the text could fill.
  const auto braces = static_cast<std::size_t>(std::count(text.begin(), text.end(), '{'));
  entries.reserve(std::min(braces, text.size() / 13));
  if (!in.take('[')) return std::nullopt;
  if (!in.take(']')) {
    do {
      ListedGoal one;
      std::tie(one.line, one.column) = in.position();
      if (!entry(in, goals, one)) return std::nullopt;
      entries.push_back(std::move(one));
    } while (in.take(','));
    if (!in.take(']')) return std::nullopt;
  }
  if (!in.at_end()) return std::nullopt;
  return entries;
}

}  // namespace foon::detail
