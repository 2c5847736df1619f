#include "foon/meaning/wordnet.h"

#include <wn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace foon {

namespace {

std::mutex library_lock;

/// WordNet 3.0 has 45 lexicographer files (lexfiles[] in the library).
constexpr int lexicographer_files = 45;

/// The C library reports its troubles through this hook; they become "not a word".
int quiet(char* /*message*/) {
  return -1;
}

/// WordNet writes collocations with underscores ("frying_pan"); labels have spaces.
std::string to_label(std::string_view word) {
  std::string label(word);
  std::replace(label.begin(), label.end(), '_', ' ');
  // Adjectives may carry a syntactic marker: "ripe(a)".
  if (const auto marker = label.find('('); marker != std::string::npos) label.erase(marker);
  std::transform(label.begin(), label.end(), label.begin(), [](unsigned char c) { return std::tolower(c); });
  return label;
}

std::string to_wordnet(std::string_view label) {
  std::string word(label);
  std::replace(word.begin(), word.end(), ' ', '_');
  return word;
}

/// Answers are kept: a merge asks about the same labels many times.
std::map<std::pair<int, std::string>, std::vector<std::string>> base_form_cache;
std::map<std::pair<int, std::string>, std::vector<SenseId>> sense_cache;
std::map<SenseId, std::optional<Sense>> synset_cache;

/// Whether WordNet's index has the word in this part of speech (the lock is held).
bool in_index(const std::string& word, int pos) {
  std::string copy = word;
  IndexPtr index = index_lookup(copy.data(), pos);
  if (index == nullptr) return false;
  free_index(index);
  return true;
}

/// The library finds a word by a binary search over its index file, each probe a seek and
/// a read of the file. Each index is read once into memory instead (6 MB in all), and the
/// library is handed a stream over that memory: a lookup then makes no system call.
void read_indexes_whole() {
  static std::vector<std::string> contents(NUMPARTS + 1);
  for (int pos = 1; pos <= NUMPARTS; ++pos) {
    FILE* index = indexfps[pos];
    if (index == nullptr) continue;
    std::string text;
    char buffer[1 << 16];
    std::rewind(index);
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, index)) > 0;) text.append(buffer, got);
    if (std::ferror(index) || text.empty()) continue;  // the library keeps reading the file itself
    contents[pos] = std::move(text);
    FILE* in_memory = fmemopen(contents[pos].data(), contents[pos].size(), "r");
    if (in_memory == nullptr) continue;
    std::fclose(index);
    indexfps[pos] = in_memory;
  }
}

}  // namespace

bool wordnet_can_look_up(std::string_view label) {
  if (label.empty() || label.size() > WordNet::longest_word) return false;
  return std::all_of(label.begin(), label.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == ' ' || c == '-' || c == '\'' || c == '.';
  });
}

WordNet& WordNet::instance() {
  static WordNet wordnet;
  return wordnet;
}

WordNet::WordNet() {
  const std::lock_guard lock(library_lock);
  display_message = quiet;
  available_ = wninit() == 0;
  if (available_) read_indexes_whole();
  if (!available_) {
    const char* folder = std::getenv("WNSEARCHDIR");
    missing_note_ = std::string("WordNet's database is not installed (nothing in ") +
                    (folder != nullptr ? folder : "/usr/share/wordnet") +
                    "; Debian's package wordnet-base): labels are compared by spelling only";
  }
}

std::vector<std::string> WordNet::base_forms(std::string_view label, PartOfSpeech pos) {
  if (!available_ || !wordnet_can_look_up(label)) return {};
  const std::lock_guard lock(library_lock);
  const int part = static_cast<int>(pos);
  const auto key = std::make_pair(part, std::string(label));
  if (const auto found = base_form_cache.find(key); found != base_form_cache.end()) return found->second;
  std::vector<std::string> forms;
  std::string word = to_wordnet(label);
  if (in_index(word, part)) forms.push_back(std::string(label));
  for (char* form = morphstr(word.data(), part); form != nullptr; form = morphstr(nullptr, part)) {
    std::string base = to_label(form);
    if (std::find(forms.begin(), forms.end(), base) == forms.end()) forms.push_back(std::move(base));
  }
  base_form_cache.emplace(key, forms);
  return forms;
}

std::vector<SenseId> WordNet::senses(std::string_view label, PartOfSpeech pos) {
  const std::vector<std::string> forms = base_forms(label, pos);
  if (forms.empty()) return {};
  const std::lock_guard lock(library_lock);
  const int part = static_cast<int>(pos);
  const auto key = std::make_pair(part, std::string(label));
  if (const auto found = sense_cache.find(key); found != sense_cache.end()) return found->second;
  std::vector<SenseId> ids;
  for (const auto& form : forms) {
    std::string word = to_wordnet(form);
    IndexPtr index = index_lookup(word.data(), part);
    if (index == nullptr) continue;
    for (int i = 0; i < index->off_cnt; ++i) {
      const SenseId id{pos, static_cast<long>(index->offset[i])};
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
    free_index(index);
  }
  sense_cache.emplace(key, ids);
  return ids;
}

std::optional<Sense> WordNet::sense(SenseId id) {
  if (!available_) return std::nullopt;
  const std::lock_guard lock(library_lock);
  if (const auto found = synset_cache.find(id); found != synset_cache.end()) return found->second;
  std::optional<Sense> result;
  SynsetPtr synset = read_synset(static_cast<int>(id.pos), id.offset, nullptr);
  if (synset != nullptr) {
    Sense sense;
    sense.id = id;
    if (synset->fnum >= 0 && synset->fnum < lexicographer_files) {
      sense.lexicographer_file = lexfiles[synset->fnum];
    }
    for (int i = 0; i < synset->wcount; ++i) sense.words.push_back(to_label(synset->words[i]));
    for (int i = 0; i < synset->ptrcount; ++i) {
      if (synset->ptrtyp[i] != HYPERPTR) continue;
      const int part = synset->ppos[i];
      if (part >= 1 && part <= 3) sense.hypernyms.push_back({static_cast<PartOfSpeech>(part), synset->ptroff[i]});
    }
    free_synset(synset);
    result = std::move(sense);
  }
  synset_cache.emplace(id, result);
  return result;
}

}  // namespace foon
