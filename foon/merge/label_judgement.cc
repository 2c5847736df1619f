#include "foon/merge/label_judgement.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <iterator>

#include "foon/meaning/label_meaning.h"
#include "foon/meaning/wordnet.h"
#include "foon/util/enum_names.h"
#include "foon/util/text_util.h"
#include "foon/util/unicode.h"

namespace foon::merge {

namespace {

bool has_digit(const std::string& word) {
  return std::any_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// A misspelling is rare beside the right spelling; two real words that differ by a
/// letter ("fried", "dried") are both common. Used only when WordNet cannot tell words.
constexpr std::size_t typo_rarity = 4;

/// With WordNet, a label that is no word may be two letters left out or put in away from
/// its word once it has this many letters ("cinammon", "uncook").
constexpr std::size_t two_edits_for_non_words = 6;

std::optional<Judgement> judge_by_spelling(const CountedLabel& a, const CountedLabel& b) {
  if (singular(a.label) == b.label || singular(b.label) == a.label) {
    return Judgement{SameBecause::inflection, "one is the plural of the other", std::nullopt};
  }
  const std::size_t shorter = std::min(a.label.size(), b.label.size());
  if (shorter < shortest_compared) return std::nullopt;
  if (std::min(a.uses, b.uses) * typo_rarity > std::max(a.uses, b.uses)) return std::nullopt;
  // Labels with digits ("step 1", "step 2") are numbered things, not misspellings.
  if (has_digit(a.label) || has_digit(b.label)) return std::nullopt;
  const std::size_t edits = allowed_edits(shorter);
  if (edit_distance(a.label, b.label, edits) > edits) return std::nullopt;
  return Judgement{SameBecause::misspelling, "one edit apart, and one is used a quarter as often", std::nullopt};
}

/// The words of `label` that `other` does not have in the same place, when both have as
/// many words; else the whole label.
std::vector<std::string> differing_words(const std::string& label, const std::string& other) {
  const auto words = split(label, ' ');
  const auto other_words = split(other, ' ');
  if (words.size() != other_words.size() || words.size() == 1) return {label};
  std::vector<std::string> differing;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] != other_words[i]) differing.push_back(words[i]);
  }
  return differing;
}

/// Why the label is no word of its kind, or "" when it is one.
std::string why_no_word(const std::string& label, const std::string& other, VocabularyKind kind) {
  if (is_word(label, kind)) return "";
  const auto differing = differing_words(label, other);
  for (const auto& word : differing) {
    if (word == label || !is_word(word, kind)) {
      const std::string what = kind == VocabularyKind::object   ? "a kitchen noun"
                               : kind == VocabularyKind::motion ? "a verb"
                                                                : "a word";
      std::string why = "'";
      why += word;
      why += "' is not ";
      why += what;
      return why + " in WordNet";
    }
  }
  return "";
}

/// The fewest letters left out of one or put into it to make the other (a changed letter
/// counts two), giving up beyond limit.
std::size_t indel_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t longer = std::max(a.size(), b.size()), shorter = std::min(a.size(), b.size());
  if (longer - shorter > limit || longer > WordNet::longest_word) return limit + 1;
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      current[j] = a[i - 1] == b[j - 1] ? previous[j - 1] : std::min(previous[j], current[j - 1]) + 1;
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

/// "unpeeled" is the opposite of "peeled", not its misspelling.
bool negates(const std::string& a, const std::string& b) {
  for (const std::string_view prefix : {"un", "non", "non-"}) {
    if (a.size() == b.size() + prefix.size() && a.starts_with(prefix) && a.ends_with(b)) return true;
  }
  return false;
}

std::optional<Judgement> judge_misspelling(const CountedLabel& a, const CountedLabel& b, VocabularyKind kind) {
  const std::size_t shorter = std::min(a.label.size(), b.label.size());
  if (shorter < shortest_compared || has_digit(a.label) || has_digit(b.label)) return std::nullopt;
  if (negates(a.label, b.label) || negates(b.label, a.label)) return std::nullopt;
  const std::string a_no_word = why_no_word(a.label, b.label, kind);
  const std::string b_no_word = why_no_word(b.label, a.label, kind);
  if (a_no_word.empty() && b_no_word.empty()) return std::nullopt;  // two words: "batter", "butter"
  // One edit, two for long labels; or two letters left out or put in ("uncook", "cinammon").
  const std::size_t edits = allowed_edits(shorter);
  const bool near = edit_distance(a.label, b.label, edits) <= edits ||
                    (shorter >= two_edits_for_non_words && indel_distance(a.label, b.label, most_edits) <= most_edits);
  if (!near) return std::nullopt;
  // The label that is no word is the misspelt one; of two, the rarer.
  const bool a_misspelt =
      !a_no_word.empty() && (b_no_word.empty() || a.uses < b.uses || (a.uses == b.uses && a.label < b.label));
  return Judgement{SameBecause::misspelling, a_misspelt ? a_no_word : b_no_word, a_misspelt};
}

/// An object both states are said of, if any.
std::optional<std::string> said_of_both(const CountedLabel& a, const CountedLabel& b) {
  if (a.said_of == nullptr || b.said_of == nullptr) return std::nullopt;
  std::vector<std::string> both;
  std::set_intersection(a.said_of->begin(), a.said_of->end(), b.said_of->begin(), b.said_of->end(),
                        std::back_inserter(both));
  if (both.empty()) return std::nullopt;
  return "'" + both.front() + "'";
}

/// The code points of a UTF-8 text: "U+0065 U+0301".
std::string code_points(std::string_view text) {
  std::string points;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    std::uint32_t point = length == 1 ? lead : lead & (0x3Fu >> (length - 1));
    for (std::size_t k = 1; k < length && i + k < text.size(); ++k) {
      point = point << 6 | (static_cast<unsigned char>(text[i + k]) & 0x3Fu);
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(point));
    if (!points.empty()) points += ' ';
    points += hex;
    i += length;
  }
  return points;
}

/// Where two labels of one normal form differ, as code points, since they look alike:
/// "the first has U+0065 U+0301 where the second has U+00E9, the same in Unicode's normal
/// form C"; "one" and "the other" when which comes first in the warning is not known yet.
std::string differing_code_points(std::string_view a, std::string_view b, bool a_first) {
  // The same bytes before and after, each cut back to where a character starts in both.
  const auto boundary = [](std::string_view text, std::size_t at) {
    return at >= text.size() || (static_cast<unsigned char>(text[at]) & 0xC0) != 0x80;
  };
  std::size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  while (head > 0 && !(boundary(a, head) && boundary(b, head))) --head;
  std::size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head && a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) ++tail;
  while (tail > 0 && !(boundary(a, a.size() - tail) && boundary(b, b.size() - tail))) --tail;
  return std::string(a_first ? "the first has " : "one has ") + code_points(a.substr(head, a.size() - head - tail)) +
         (a_first ? " where the second has " : " where the other has ") +
         code_points(b.substr(head, b.size() - head - tail)) + ", the same in Unicode's normal form C";
}

std::string senses_text(const Sense& sense) {
  return sense.lexicographer_file + ": " + join(sense.words, ", ");
}

}  // namespace

std::string same_because_name(SameBecause reason) {
  static constexpr EnumNames<SameBecause, 5> reasons{{{{SameBecause::spacing, "spacing"},
                                                       {SameBecause::inflection, "inflection"},
                                                       {SameBecause::misspelling, "misspelling"},
                                                       {SameBecause::synonym, "synonym"},
                                                       {SameBecause::normal_form, "normal form"}}}};
  return reasons.name(reason);
}

std::size_t allowed_edits(std::size_t length) {
  return length >= 10 ? 2 : 1;
}

std::string letters_only(const std::string& label) {
  std::string letters;
  for (const char c : label) {
    if (c != ' ' && c != '-' && c != '_') letters += c;
  }
  return letters;
}

std::optional<Judgement> judge_labels(const CountedLabel& a, const CountedLabel& b, VocabularyKind kind,
                                      bool by_meaning) {
  if (const std::string composed = nfc(a.label); composed == nfc(b.label)) {
    // The one not in NFC is the variant, said first (of two, the rarer, as for any other pair).
    const bool a_composed = composed == a.label, b_composed = composed == b.label;
    if (a_composed == b_composed) {
      return Judgement{SameBecause::normal_form, differing_code_points(a.label, b.label, false), std::nullopt};
    }
    const CountedLabel& variant = a_composed ? b : a;
    const CountedLabel& canonical = a_composed ? a : b;
    return Judgement{SameBecause::normal_form, differing_code_points(variant.label, canonical.label, true), b_composed};
  }
  if (letters_only(a.label) == letters_only(b.label)) {
    return Judgement{SameBecause::spacing, "the same letters but for blanks and hyphens", std::nullopt};
  }
  // Only plain lower-case labels can be looked up ("crème fraîche" cannot).
  if (!by_meaning || !wordnet_can_look_up(a.label) || !wordnet_can_look_up(b.label)) return judge_by_spelling(a, b);

  const auto forms_a = base_forms(a.label, kind);
  const auto forms_b = base_forms(b.label, kind);
  for (const auto& form : forms_a) {
    if (std::find(forms_b.begin(), forms_b.end(), form) == forms_b.end()) continue;
    const Inflection inflection_a = inflection_of(a.label, kind), inflection_b = inflection_of(b.label, kind);
    if (inflection_a == inflection_b) {
      return Judgement{SameBecause::inflection, "both are forms of '" + form + "'", std::nullopt};
    }
    if (inflection_a == Inflection::progressive || inflection_b == Inflection::progressive) break;  // "boiling"
    if (const auto object = said_of_both(a, b)) {
      return Judgement{SameBecause::inflection, "both are forms of '" + form + "' said of " + *object, std::nullopt};
    }
    break;
  }
  // A plural WordNet does not know ("hashbrowns").
  if ((singular(a.label) == b.label || singular(b.label) == a.label) && (forms_a.empty() || forms_b.empty())) {
    return Judgement{SameBecause::inflection, "one is the plural of the other", std::nullopt};
  }
  if (auto misspelling = judge_misspelling(a, b, kind)) return misspelling;
  if (kind != VocabularyKind::object) return std::nullopt;
  const auto sense = synonym_sense(a.label, b.label);
  if (!sense) return std::nullopt;
  return Judgement{SameBecause::synonym, "one sense in WordNet (" + senses_text(*sense) + ")", std::nullopt};
}

}  // namespace foon::merge
