// foon-retrieve's command line, as the tool parses it (retriever/options.h).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "retriever/options.h"

namespace foon::retrieve {
namespace {

Arguments parsed(std::vector<std::string> words) {
  words.insert(words.begin(), {"foon-retrieve", "--foon", "f.txt", "--kitchen", "k.json", "--goal", "tea"});
  std::vector<char*> argv;
  argv.reserve(words.size());
  for (auto& word : words) argv.push_back(word.data());
  return *parse_arguments(static_cast<int>(argv.size()), argv.data());
}

TEST(RetrieveOptions, EveryGoalHasTenSecondsByEachMethodUnlessTheTimeLimitSaysOtherwise) {
  EXPECT_EQ(parsed({}).search.options.time_limit, 10);
  EXPECT_EQ(parsed({"--time-limit", "0"}).search.options.time_limit, 0);  // no limit
  EXPECT_EQ(parsed({"--time-limit", "2.5"}).search.options.time_limit, 2.5);
}

}  // namespace
}  // namespace foon::retrieve
