// An enum's names as one table (foon/util/enum_names.h): each way from the same rows.

#include "foon/util/enum_names.h"

#include <gtest/gtest.h>

#include "foon/core/identity.h"
#include "foon/core/vocabulary_kind.h"
#include "foon/util/diagnostics.h"

namespace foon {
namespace {

enum class Colour { red, green };
constexpr EnumNames<Colour, 2> colours{{{{Colour::red, "red"}, {Colour::green, "green"}}}};

TEST(EnumNames, NameAndValueComeFromOneRow) {
  static_assert(std::string_view(colours.name(Colour::green)) == "green");
  static_assert(colours.value("red") == Colour::red);
  EXPECT_EQ(colours.value("blue"), std::nullopt);
  EXPECT_EQ(colours.value(""), std::nullopt);
}

TEST(EnumNames, TheLibrarysNamesRoundTrip) {
  for (const auto kind : {VocabularyKind::object, VocabularyKind::state, VocabularyKind::motion}) {
    EXPECT_EQ(vocabulary_kinds.value(vocabulary_kind_name(kind)), kind);
  }
  for (const auto model : {ObjectModel::level1, ObjectModel::level2, ObjectModel::level3, ObjectModel::assignment}) {
    EXPECT_EQ(parse_object_model(object_model_name(model)), model);
  }
  EXPECT_EQ(parse_object_model("3"), ObjectModel::level3);
  EXPECT_EQ(parse_object_model("4"), std::nullopt);
  EXPECT_EQ(parse_object_model("level4"), std::nullopt);
  EXPECT_STREQ(severity_name(Severity::warning), "warning");
}

}  // namespace
}  // namespace foon
