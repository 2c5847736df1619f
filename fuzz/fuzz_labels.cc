// libFuzzer target: two labels (the input split at its first line break) judged by meaning
// and by spelling, looked up in WordNet, and offered as substitutes for each other.
// Labels come from files anyone may write, and WordNet's C library copies words into
// fixed buffers: nothing may crash, and the judgement must not depend on the order.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "foon/meaning/label_meaning.h"
#include "foon/merge/label_judgement.h"
#include "foon/query/substitutes.h"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find('\n');
  const std::string a(text.substr(0, split));
  const std::string b(split == std::string_view::npos ? std::string_view() : text.substr(split + 1));
  for (const auto kind : {foon::VocabularyKind::object, foon::VocabularyKind::state, foon::VocabularyKind::motion}) {
    (void)foon::is_word(a, kind);
    (void)foon::base_forms(a, kind);
    (void)foon::inflection_of(a, kind);
    for (const bool by_meaning : {true, false}) {
      const auto one_way = foon::merge::judge_labels({a, 1}, {b, 1}, kind, by_meaning);
      const auto other_way = foon::merge::judge_labels({b, 1}, {a, 1}, kind, by_meaning);
      check(one_way.has_value() == other_way.has_value());
      if (one_way) check(one_way->reason == other_way->reason);
    }
  }
  (void)foon::kitchen_senses(a);
  const auto synonym = foon::synonym_sense(a, b);
  check(synonym.has_value() == foon::synonym_sense(b, a).has_value());
  (void)foon::retrieve::substitutes_for(a, {b});
  return 0;
}
