#pragma once
/// Foon: a functional object-oriented network on Boost.Graph.
///
/// Object vertices are distinct objects under the network's object model; every functional
/// unit has one motion vertex, with edges input object → motion → output object. The
/// units themselves are kept as read (see model.h); the graph indexes them.

#include <boost/graph/adjacency_list.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "foon/identity.h"
#include "foon/model.h"

namespace foon {

enum class NodeKind { object, motion };

/// Bundled vertex property: what the vertex is and where its data lives.
struct NodeProperties {
  NodeKind kind = NodeKind::object;
  std::size_t index = 0;  ///< into Foon::object(i) for objects, Foon::units() for motions
};

// Edges in a vector rather than Boost's default list: one allocation per edge saved, and
// edges are never removed.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, NodeProperties,
                                    boost::no_property, boost::no_property, boost::vecS>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

/// A FOON: its functional units as read, and the graph of them.
///
/// The graph and the object index are built when first asked for, and kept up to date
/// from then on: a reader or a merger that only passes units along never pays for them.
class Foon {
 public:
  explicit Foon(ObjectModel model = ObjectModel::level3) : model_(model) {}
  Foon(const Foon&) = default;
  Foon& operator=(const Foon&) = default;
  /// Boost 1.74's adjacency_list copies when moved; swapping it makes moves cheap.
  Foon(Foon&& other) noexcept;
  Foon& operator=(Foon&& other) noexcept;

  ObjectModel model() const { return model_; }

  /// Appends a unit. Once the graph exists, indexing it costs O(its size): objects equal
  /// under model() share one vertex. Duplicate units are not detected here (that is the
  /// merger's job). Returns its index.
  std::size_t add_unit(FunctionalUnit unit);
  /// Appends many units at once (a merger's result: no copy, no regrowth).
  void add_units(std::vector<FunctionalUnit> units);
  const std::vector<FunctionalUnit>& units() const { return units_; }
  /// Hands the units over (for a merger that changes them), leaving no unit here; the
  /// comments stay.
  std::vector<FunctionalUnit> release_units();

  std::size_t object_count() const { return index().objects.size(); }
  /// The first node seen of distinct object i.
  const ObjectNode& object(std::size_t i) const;
  std::optional<std::size_t> find_object(const ObjectNode& object) const;
  std::optional<std::size_t> find_object_by_key(const std::string& key) const;

  /// Distinct objects a unit takes and makes, in the order written (repeats removed).
  std::vector<std::size_t> unit_inputs(std::size_t unit) const;
  std::vector<std::size_t> unit_outputs(std::size_t unit) const;
  /// Units that output object i, in insertion order.
  std::vector<std::size_t> producers(std::size_t object) const;
  /// Units that take object i as an input, in insertion order.
  std::vector<std::size_t> consumers(std::size_t object) const;

  const Graph& graph() const { return index().graph; }
  Vertex object_vertex(std::size_t object) const { return index().object_vertices[object]; }
  Vertex motion_vertex(std::size_t unit) const { return index().motion_vertices[unit]; }

  /// Comment lines before the first unit ("# Source:\t<url>", "# Date created:\t...").
  std::vector<std::string> header_comments;
  /// Comment lines after the last unit.
  std::vector<std::string> trailing_comments;
  /// Whether a '//' line opens the units (most files have one; some start with an object).
  bool leading_separator = true;

 private:
  /// Where the first node of a distinct object stands among the units.
  struct ObjectPlace {
    std::size_t unit;
    bool output;
    std::size_t position;
  };
  struct Index {
    Graph graph;
    std::vector<ObjectPlace> objects;
    std::vector<Vertex> object_vertices;
    std::vector<Vertex> motion_vertices;
    std::unordered_map<std::string, std::size_t> by_key;
    std::string key_buffer;  // reused from object to object
  };

  /// The indices (into objects or units) at the other end of a vertex's in- or out-edges.
  std::vector<std::size_t> sources_of(Vertex vertex) const;
  std::vector<std::size_t> targets_of(Vertex vertex) const;
  /// The index, extended first to the units added since it was last used.
  const Index& index() const;
  void index_unit(std::size_t unit) const;
  std::size_t intern_object(std::size_t unit, bool output, std::size_t position) const;

  ObjectModel model_;
  std::vector<FunctionalUnit> units_;
  mutable Index index_;
  mutable std::size_t indexed_units_ = 0;
};

}  // namespace foon
