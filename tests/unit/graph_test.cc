#include <gtest/gtest.h>

#include "foon/formats/formats.h"

namespace foon {
namespace {

// Two units make "onion chopped": the first by chopping, the second by dicing; a third
// consumes it.
constexpr const char* text =
    "O\tonion\t1\nS\twhole\nO\tknife\t0\nM\tchop\t<Assumed>\nO\tonion\t1\nS\tchopped\nO\tknife\t0\n//\n"
    "O\tonion\t1\nS\twhole\nM\tdice\t<Assumed>\nO\tonion\t1\nS\tchopped\n//\n"
    "O\tonion\t1\nS\tchopped\nO\tpan\t0\nM\tfry\t<Assumed>\nO\tonion\t0\nS\tfried\n//\n";

TEST(Foon, ObjectsEqualUnderTheModelShareOneVertex) {
  const Foon foon = read_text(text, "g.txt").foon;
  EXPECT_EQ(foon.unit_count(), 3u);
  EXPECT_EQ(foon.object_count(), 5u);  // onion whole, knife, onion chopped, pan, onion fried
  EXPECT_EQ(num_vertices(foon.network()), 8u);
  EXPECT_EQ(num_edges(foon.network()), 9u);
  const Foon by_label = read_text(text, "g.txt", ObjectModel::level1).foon;
  EXPECT_EQ(by_label.object_count(), 3u);  // onion, knife, pan
}

TEST(Foon, ProducersAndConsumersComeInInsertionOrder) {
  const Foon foon = read_text(text, "g.txt").foon;
  ObjectNode chopped;
  chopped.label = "onion";
  chopped.states = {State{.label = "chopped"}};
  const auto object = foon.find_object(chopped);
  ASSERT_TRUE(object);
  EXPECT_EQ(to_vector(foon.producers(*object)), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(to_vector(foon.consumers(*object)), std::vector<std::size_t>{2});
  EXPECT_EQ(foon.unit_inputs(0).size(), 2u);
  EXPECT_EQ(foon.unit_outputs(0).size(), 2u);
  const auto knife = foon.find_object(foon.unit(0).inputs[1]);
  ASSERT_TRUE(knife);
  // The knife a motion leaves unchanged stands on both sides: its own producer.
  EXPECT_EQ(to_vector(foon.producers(*knife)), std::vector<std::size_t>{0});
  EXPECT_EQ(to_vector(foon.consumers(*knife)), std::vector<std::size_t>{0});
}

TEST(Foon, AnObjectListedTwiceOnOneSideGetsOneEdge) {
  const Foon foon = read_text("O\tpot\t0\nO\tpot\t0\nM\tstir\t<Assumed>\nO\tpot\t0\n//\n", "t.txt").foon;
  EXPECT_EQ(foon.unit(0).inputs.size(), 2u);  // the unit is kept as written
  EXPECT_EQ(foon.unit_inputs(0).size(), 1u);
}

TEST(Foon, AReaderAskedToSkipTheIndexLeavesAWholeStoreThatIndexesLater) {
  Foon foon = read_text(text, "g.txt", ObjectModel::level3, {}, Indexing::skip).foon;
  EXPECT_FALSE(foon.indexed());
  EXPECT_EQ(foon.unit_count(), 3u);
  EXPECT_THROW((void)foon.object_count(), std::logic_error);
  foon.build_index();
  const Foon indexed = read_text(text, "g.txt").foon;
  EXPECT_EQ(foon.object_count(), indexed.object_count());
  EXPECT_EQ(num_edges(foon.network()), num_edges(indexed.network()));
}

}  // namespace
}  // namespace foon
