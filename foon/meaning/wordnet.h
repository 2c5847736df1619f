#pragma once
/// WordNet, read through its own C library (Debian's wordnet-dev, linked in; the database
/// is Debian's wordnet-base, found where WNSEARCHDIR says or in /usr/share/wordnet): which
/// labels are words, their base forms ("ribs" → "rib"), the senses they have, and each
/// sense's synonyms and hypernyms.
///
/// Labels come from files anyone may write, and the C library copies words into fixed
/// buffers: only a label of at most `longest_word` bytes of lower-case ASCII letters,
/// digits, spaces, hyphens, apostrophes and full stops ever reaches it; any other label
/// is simply not a word. The library keeps global state, so every call holds one lock.
///
/// Without the database the tools work as before: `available()` is false, every label is
/// unknown, and `missing_note()` says so once.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foon {

enum class PartOfSpeech { noun = 1, verb = 2, adjective = 3 };

/// One sense: a synset of WordNet, named by its part of speech and its offset in the data file.
struct SenseId {
  PartOfSpeech pos = PartOfSpeech::noun;
  long offset = 0;
  bool operator==(const SenseId&) const = default;
  auto operator<=>(const SenseId&) const = default;
};

struct Sense {
  SenseId id;
  std::string lexicographer_file;  ///< its topic: "noun.food", "noun.artifact", "verb.contact"...
  std::vector<std::string> words;  ///< its synonyms, lower case, with spaces ("frying pan")
  std::vector<SenseId> hypernyms;  ///< the senses it is a kind of
};

class WordNet {
 public:
  static constexpr std::size_t longest_word = 64;

  /// The one database of the process, opened on first use.
  static WordNet& instance();

  bool available() const { return available_; }
  /// "WordNet is not installed (no database in DIR): ..."; empty when available.
  const std::string& missing_note() const { return missing_note_; }

  /// The label's base forms in this part of speech: itself when WordNet has it, and what
  /// Morphy makes of it ("ribs" → "rib", "sauteed" → "saute"). Empty when it is no word.
  std::vector<std::string> base_forms(std::string_view label, PartOfSpeech pos);
  /// The senses of the label's base forms, most frequent first.
  std::vector<SenseId> senses(std::string_view label, PartOfSpeech pos);
  /// The sense's topic, synonyms and hypernyms; nullopt for an offset the database lacks.
  std::optional<Sense> sense(SenseId id);

  WordNet(const WordNet&) = delete;
  WordNet& operator=(const WordNet&) = delete;

 private:
  WordNet();

  bool available_ = false;
  std::string missing_note_;
};

/// True when the label is plain enough to hand to the C library (see above).
bool wordnet_can_look_up(std::string_view label);

}  // namespace foon
