// A narration's verb and nouns: a few rules of English, no dictionary.

#include "foon/annotation/segments/narration.h"

#include <algorithm>
#include <array>

#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

/// Words before the verb that say how, not what: "still cutting", "continue peeling".
constexpr std::array<std::string_view, 14> adverbs = {"still", "continue", "continues", "continuing", "keep",
                                                      "keeps", "then",     "again",     "also",       "now",
                                                      "just",  "start",    "starts",    "to"};
/// Particles that always belong to the verb before them ("pick up", "put down").
constexpr std::array<std::string_view, 10> particles = {"up",   "down", "off",   "out",    "back",
                                                        "away", "over", "apart", "around", "together"};
/// Words that separate nouns, the relation each says (the longest first).
constexpr std::array<std::string_view, 17> separators = {"on top of", "out of", "in to", "into", "inside", "onto",
                                                         "in",        "on",     "from",  "with", "to",     "and",
                                                         "of",        "off",    "under", "over", "at"};
constexpr std::array<std::string_view, 13> determiners = {"the", "a",   "an",    "some", "more", "my",   "his",
                                                          "her", "its", "their", "this", "that", "these"};

template <std::size_t N>
bool one_of(const std::array<std::string_view, N>& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

/// The forms a narration's word may stand for, most likely first: "dicing" is dice,
/// "stirring" stir, "cuts" cut.
std::vector<std::string> verb_forms(const std::string& word) {
  std::vector<std::string> forms = {word};
  if (word.size() > 4 && word.compare(word.size() - 3, 3, "ing") == 0) {
    const std::string stem = word.substr(0, word.size() - 3);
    forms.push_back(stem);
    forms.push_back(stem + "e");
    if (stem.size() > 2 && stem[stem.size() - 1] == stem[stem.size() - 2])
      forms.push_back(stem.substr(0, stem.size() - 1));
  }
  if (word.size() > 3 && word.back() == 's') {
    forms.push_back(word.substr(0, word.size() - 1));
    if (word.compare(word.size() - 2, 2, "es") == 0) forms.push_back(word.substr(0, word.size() - 2));
  }
  return forms;
}

std::vector<std::string> words_of(std::string_view text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == ',' || c == ';') {
      if (!word.empty()) words.push_back(to_lower(word));
      word.clear();
      if (c == ',') words.emplace_back("and");  // "salt, pepper": two nouns
    } else {
      word.push_back(c);
    }
  }
  if (!word.empty()) words.push_back(to_lower(word));
  return words;
}

/// The separator that starts at words[i], and how many words it takes; 0 when none.
std::size_t separator_at(const std::vector<std::string>& words, std::size_t i, std::string& which) {
  for (const auto separator : separators) {
    const auto parts = split(separator, ' ');
    if (i + parts.size() > words.size()) continue;
    bool same = true;
    for (std::size_t k = 0; k < parts.size() && same; ++k) same = words[i + k] == parts[k];
    if (same) {
      which = std::string(separator) == "in to" ? "into" : std::string(separator);
      return parts.size();
    }
  }
  return 0;
}

/// The noun phrases after the verb, each with the separator before it.
std::vector<SegmentNoun> phrases_of(const std::vector<std::string>& words, std::size_t from) {
  std::vector<SegmentNoun> nouns;
  SegmentNoun current;
  const auto close = [&] {
    if (!current.word.empty()) nouns.push_back(current);
    current = SegmentNoun{};
  };
  for (std::size_t i = from; i < words.size();) {
    std::string which;
    if (const std::size_t taken = separator_at(words, i, which)) {
      close();
      current.preposition = which;
      i += taken;
      continue;
    }
    if (!one_of(determiners, words[i])) current.word += (current.word.empty() ? "" : " ") + words[i];
    ++i;
  }
  close();
  return nouns;
}

}  // namespace

NarrationWords parse_narration(std::string_view narration, const std::function<bool(const std::string&)>& known) {
  const auto words = words_of(narration);
  NarrationWords result;
  std::size_t i = 0;
  while (i + 1 < words.size() && one_of(adverbs, words[i])) ++i;
  if (i >= words.size()) return result;
  const auto forms = verb_forms(words[i]);
  result.verb = forms.front();
  for (const auto& form : forms) {
    if (known(form)) {
      result.verb = form;
      break;
    }
  }
  ++i;
  // "pick up", "turn on": a particle right after the verb is part of it; "put in" only
  // when the map knows the verb so ("put in carrot", but "put carrot in pan").
  if (i < words.size()) {
    const std::string joined = result.verb + "-" + words[i];
    const bool particle =
        one_of(particles, words[i]) ||
        ((words[i] == "on" || words[i] == "in" || words[i] == "into" || words[i] == "onto") && known(joined));
    if (particle) {
      result.verb = joined;
      ++i;
    }
  }
  result.nouns = phrases_of(words, i);
  return result;
}

void attach_prepositions(std::string_view narration, std::vector<SegmentNoun>& nouns) {
  const auto words = words_of(narration);
  // The narration's words, each with the separator last seen before it.
  std::vector<std::string> before(words.size());
  std::string last;
  for (std::size_t i = 0; i < words.size();) {
    std::string which;
    if (const std::size_t taken = separator_at(words, i, which)) {
      last = which;
      for (std::size_t k = 0; k < taken; ++k) before[i + k] = "";
      i += taken;
      continue;
    }
    before[i] = last;
    ++i;
  }
  // Each noun's head ("board" of board:cutting) found after the one before it.
  std::size_t from = 1;  // the verb is first
  for (auto& noun : nouns) {
    const std::string head = to_lower(split(noun.word, ':').front());
    for (std::size_t i = from; i < words.size(); ++i) {
      const std::string& word = words[i];
      if (word == head || word == head + "s" || word == head + "es" || (head.size() > 1 && word + "s" == head)) {
        noun.preposition = before[i];
        from = i + 1;
        break;
      }
    }
  }
}

bool is_container_preposition(std::string_view preposition) {
  return preposition == "in" || preposition == "into" || preposition == "inside" || preposition == "on" ||
         preposition == "onto" || preposition == "on top of";
}

std::string relation_of(std::string_view preposition) {
  return preposition == "on" || preposition == "onto" || preposition == "on top of" ? "on" : "in";
}

}  // namespace foon::annotate
