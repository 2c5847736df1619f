#pragma once
/// The arrays a FOON is stored and indexed in, as they are: what a pack file holds. The
/// pack writer reads them through Foon::arrays(), a const view; the pack reader maps a
/// file's sections into them, checks every id, range and table entry (pack_checks.cc),
/// and only then hands them to Foon::adopt(). So nothing outside the core reaches into a
/// Foon.

#include <cstdint>

#include "foon/core/column.h"
#include "foon/core/label_table.h"
#include "foon/core/records.h"

namespace foon {

/// The index's arrays (index.cc builds them).
struct FoonIndex {
  Column<LabelId> lowered;              // label -> its lowered label
  Column<std::uint32_t> node_objects;   // node -> object, or none
  Column<std::uint32_t> object_nodes;   // object -> its first node
  Column<std::uint64_t> object_slots;   // hash table of objects by key
  Column<std::uint64_t> object_hashes;  // the hash of each object's key
  // The ranges: a unit's inputs at 2u, its outputs at 2u+1; producers and consumers by
  // object (network.h reads them as Boost.Graph's adjacency).
  Column<std::uint32_t> unit_object_begin, unit_objects;
  Column<std::uint32_t> producer_begin, producers;
  Column<std::uint32_t> consumer_begin, consumers;
};

struct FoonArrays {
  LabelArrays labels;
  Column<NodeRecord> nodes;
  Column<StateRecord> states;
  Column<LabelId> ingredients;
  Column<MotionRecord> motions;
  Column<UnitRecord> units;
  Column<std::uint32_t> unit_nodes;
  Column<LabelId> comments;
  Column<std::uint32_t> source_begin;  // a unit's sources: [begin[u], begin[u+1])
  Column<SourceRecord> sources;
  Column<DemonstrationRecord> demonstrations;  // one a source, or none at all (an older pack)
  /// The index; its ranges only when indexed (lowered may be there without them: it holds
  /// for any model).
  FoonIndex index;
  bool indexed = false;
};

}  // namespace foon
