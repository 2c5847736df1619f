#pragma once
// Where the public FOON data is, and the skip-or-fail rule of the dataset tests.

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace foon::testing {

/// The data folder, or "" when it is not there.
std::string data_dir();
/// FOON_REQUIRE_DATASET=1: a missing data folder fails the tests instead of skipping them.
bool dataset_required();
/// The files of a folder below the data folder whose names end with extension, sorted.
std::vector<std::string> files_in(const std::string& folder, const std::string& extension);
/// A file shipped with the tests (tests/data).
std::string test_data(const std::string& name);
/// A file's bytes, exactly.
std::string read_bytes(const std::string& path);

}  // namespace foon::testing

/// The first line of every dataset test.
#define REQUIRE_DATASET()                                                                                   \
  do {                                                                                                      \
    if (foon::testing::data_dir().empty()) {                                                                \
      if (foon::testing::dataset_required()) FAIL() << "the FOON data folder " FOON_DATA_DIR " is missing"; \
      GTEST_SKIP() << "the FOON data folder " FOON_DATA_DIR " is missing";                                  \
    }                                                                                                       \
  } while (false)
