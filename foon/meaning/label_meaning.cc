#include "foon/meaning/label_meaning.h"

#include <algorithm>
#include <array>

namespace foon {

namespace {

constexpr std::array<std::string_view, 9> kitchen_topics = {"noun.food",      "noun.artifact", "noun.plant",
                                                            "noun.substance", "noun.animal",   "noun.body",
                                                            "noun.object",    "noun.quantity", "noun.shape"};

std::vector<PartOfSpeech> parts_of_speech(VocabularyKind kind) {
  switch (kind) {
    case VocabularyKind::object:
      return {PartOfSpeech::noun};
    case VocabularyKind::motion:
      return {PartOfSpeech::verb};
    case VocabularyKind::state:
      break;
  }
  return {PartOfSpeech::adjective, PartOfSpeech::verb, PartOfSpeech::noun};
}

}  // namespace

bool is_kitchen_topic(std::string_view lexicographer_file) {
  return std::find(kitchen_topics.begin(), kitchen_topics.end(), lexicographer_file) != kitchen_topics.end();
}

bool is_word(std::string_view label, VocabularyKind kind) {
  WordNet& wordnet = WordNet::instance();
  if (kind != VocabularyKind::object) {
    for (const PartOfSpeech pos : parts_of_speech(kind)) {
      if (!wordnet.base_forms(label, pos).empty()) return true;
    }
    return false;
  }
  for (const SenseId id : wordnet.senses(label, PartOfSpeech::noun)) {
    const auto sense = wordnet.sense(id);
    if (sense && is_kitchen_topic(sense->lexicographer_file)) return true;
  }
  return false;
}

std::vector<std::string> base_forms(std::string_view label, VocabularyKind kind) {
  std::vector<std::string> forms;
  for (const PartOfSpeech pos : parts_of_speech(kind)) {
    for (auto& form : WordNet::instance().base_forms(label, pos)) {
      if (std::find(forms.begin(), forms.end(), form) == forms.end()) forms.push_back(std::move(form));
    }
  }
  return forms;
}

Inflection inflection_of(std::string_view label, VocabularyKind kind) {
  if (kind == VocabularyKind::object) return Inflection::plain;
  for (const auto& base : WordNet::instance().base_forms(label, PartOfSpeech::verb)) {
    if (base == label) continue;
    if (label.ends_with("ing")) return Inflection::progressive;
    if (label.ends_with("s")) return Inflection::plain;  // "contains", "leaves"
    return Inflection::past;                             // "cubed", "ground", "frozen"
  }
  return Inflection::plain;
}

std::vector<Sense> kitchen_senses(std::string_view label) {
  WordNet& wordnet = WordNet::instance();
  std::vector<Sense> senses;
  for (const SenseId id : wordnet.senses(label, PartOfSpeech::noun)) {
    auto sense = wordnet.sense(id);
    if (sense && is_kitchen_topic(sense->lexicographer_file)) senses.push_back(std::move(*sense));
  }
  if (senses.empty()) return senses;
  // The topic: food if it has a food sense, else artifact, else its first kitchen topic.
  std::string topic = senses.front().lexicographer_file;
  for (const std::string_view preferred : {"noun.food", "noun.artifact"}) {
    const bool has = std::any_of(senses.begin(), senses.end(),
                                 [&](const Sense& sense) { return sense.lexicographer_file == preferred; });
    if (has) {
      topic = preferred;
      break;
    }
  }
  std::erase_if(senses, [&](const Sense& sense) { return sense.lexicographer_file != topic; });
  return senses;
}

std::optional<Sense> kitchen_sense(std::string_view label) {
  auto senses = kitchen_senses(label);
  if (senses.empty()) return std::nullopt;
  return std::move(senses.front());
}

namespace {

/// Whether the label is only another name of the sense's head word: it is in the synset
/// but heads none of its own kitchen senses ("cilantro" beside "coriander"; not "cake",
/// which heads "cake" though it is in "patty, cake").
bool only_another_name(std::string_view label, const Sense& sense, const std::vector<Sense>& senses) {
  if (sense.words.empty() || sense.words.front() == label) return false;
  return std::none_of(senses.begin(), senses.end(),
                      [&](const Sense& other) { return !other.words.empty() && other.words.front() == label; });
}

}  // namespace

std::optional<Sense> synonym_sense(std::string_view a, std::string_view b) {
  const auto senses_a = kitchen_senses(a);
  const auto senses_b = kitchen_senses(b);
  if (senses_a.empty() || senses_b.empty() ||
      senses_a.front().lexicographer_file != senses_b.front().lexicographer_file)
    return std::nullopt;
  // "tin can" and "can": a compound named by its last word.
  const auto last_word_is = [](std::string_view compound, std::string_view word) {
    return compound.size() > word.size() && compound.ends_with(word) &&
           compound[compound.size() - word.size() - 1] == ' ';
  };
  const bool compound = last_word_is(a, b) || last_word_is(b, a);
  for (const Sense& sense : senses_a) {
    const bool shared =
        std::any_of(senses_b.begin(), senses_b.end(), [&](const Sense& other) { return other.id == sense.id; });
    if (!shared) continue;
    if (compound || only_another_name(a, sense, senses_a) || only_another_name(b, sense, senses_b)) return sense;
  }
  return std::nullopt;
}

}  // namespace foon
