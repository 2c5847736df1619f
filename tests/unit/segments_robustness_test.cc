// The segments readers on every small corruption of the golden cases' files: each byte
// deleted, or replaced by a byte that means something to one of the formats. None may
// throw or crash, and a file read without an error gives drafts that read back as
// annotations without one (a file with an error gives no draft: draft_run.h).

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "foon/annotation/annotation.h"
#include "foon/annotation/segments/drafts.h"

namespace foon::annotate {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

SegmentMaps shipped_maps() {
  SegmentMaps maps;
  std::vector<Diagnostic> diagnostics;
  maps.verbs = read_verbs_map(file_text(std::string(FOON_SEGMENT_MAPS) + "/verbs.yaml"), "verbs.yaml", diagnostics);
  maps.nouns = read_nouns_map(file_text(std::string(FOON_SEGMENT_MAPS) + "/nouns.yaml"), "nouns.yaml", diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  return maps;
}

/// The checks of one input; a message for what failed, or "".
std::string check(const std::string& text, const SegmentMaps& maps) {
  const SegmentsRead read = read_segments(text, "x", {.source = "/videos/P01_01.MP4"});
  // Nothing of a file with an error is used (draft_from_segments makes no draft then).
  if (count_errors(read.diagnostics) > 0) return "";
  const DraftsMade made = make_drafts({{"x", &read}}, maps);
  for (const auto& draft : made.drafts) {
    const AnnotationResult back = read_annotation(draft.text, draft.video + ".yaml");
    if (!back.annotation || count_errors(back.diagnostics) > 0) {
      return "the draft of " + draft.video + " is no valid annotation: " +
             (back.diagnostics.empty() ? std::string("?") : located_message(back.diagnostics.front()));
    }
  }
  return "";
}

TEST(SegmentsRobustness, EveryByteDeletedOrReplacedIsReadOrAnErrorNeverAPartialDraft) {
  const SegmentMaps maps = shipped_maps();
  const std::string golden = std::string(FOON_TESTS_DIR) + "/golden/annotate/";
  const char replacements[] = {'\0', '\n', '\t', ',', '"', '\'', '[', ']', '{', ':', '.', '-', '9', 'x', '\xC3'};
  std::size_t inputs = 0;
  for (const char* name : {"segments-epic/epic.csv", "segments-elan-via/elan.txt", "segments-elan-via/elan-ms.txt",
                           "segments-elan-via/via.json", "segments-hostile/hostile.csv"}) {
    const std::string text = file_text(golden + name);
    ASSERT_FALSE(text.empty()) << name;
    ASSERT_EQ(check(text, maps), "") << name;
    for (std::size_t at = 0; at < text.size(); ++at) {
      std::string deleted = text;
      deleted.erase(at, 1);
      EXPECT_EQ(check(deleted, maps), "") << name << ", byte " << at << " deleted";
      for (const char replacement : replacements) {
        if (text[at] == replacement) continue;
        std::string replaced = text;
        replaced[at] = replacement;
        EXPECT_EQ(check(replaced, maps), "") << name << ", byte " << at << " made " << int(replacement);
        ++inputs;
      }
    }
  }
  EXPECT_GT(inputs, 20'000U);
}

}  // namespace
}  // namespace foon::annotate
