#pragma once
/// The FOON as Boost.Graph sees it: a directed bipartite graph whose vertices are the
/// distinct objects (0 .. objects-1) and then the units' motions (objects .. objects+units-1),
/// with an edge from each input object to its unit's motion and from the motion to each
/// output object (an object listed twice on one side of a unit gives one edge).
///
/// Network models Boost.Graph's VertexListGraph, IncidenceGraph, BidirectionalGraph and
/// AdjacencyGraph, with a vertex index and a bundled vertex property (network[v]), so that
/// the searches walk it with out_edges and in_edges and any stock BGL algorithm runs on it
/// (examples/loops.cc runs strong_components). It is a view, not a copy: the index's
/// arrays (foon.h) are its two compressed sparse rows, the out-edges (an object's
/// consumers, a motion's outputs) and the in-edges (an object's producers, a motion's
/// inputs), read in place, from memory or from a mapped pack file. A Network is a few
/// pointers: copy it freely; it lives as long as the Foon it came from is not changed.

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace foon {

/// Indices into a FOON's units or objects, contiguous in memory.
using Ids = std::span<const std::uint32_t>;

enum class NodeKind : std::uint32_t { object, motion };

/// The bundled vertex property: what the vertex is, and its object or unit index.
struct NodeProperties {
  NodeKind kind = NodeKind::object;
  std::uint32_t index = 0;  ///< into Foon::object(i) for objects, the units for motions
};

class Network {
 public:
  using vertex_descriptor = std::uint32_t;
  struct edge_descriptor {
    vertex_descriptor source = 0, target = 0;
    friend bool operator==(const edge_descriptor&, const edge_descriptor&) = default;
  };

  /// The vertices at the far ends of a vertex's edges: an array of object or unit
  /// indices, each plus the first vertex of its kind.
  class adjacency_iterator : public boost::iterator_facade<adjacency_iterator, vertex_descriptor,
                                                           boost::random_access_traversal_tag, vertex_descriptor> {
   public:
    adjacency_iterator() = default;
    adjacency_iterator(const std::uint32_t* at, std::uint32_t first) : at_(at), first_(first) {}

   private:
    friend class boost::iterator_core_access;
    vertex_descriptor dereference() const { return *at_ + first_; }
    bool equal(const adjacency_iterator& other) const { return at_ == other.at_; }
    void increment() { ++at_; }
    void decrement() { --at_; }
    void advance(std::ptrdiff_t n) { at_ += n; }
    std::ptrdiff_t distance_to(const adjacency_iterator& other) const { return other.at_ - at_; }

    const std::uint32_t* at_ = nullptr;
    std::uint32_t first_ = 0;
  };

  /// A vertex's out-edges (or in-edges): its adjacent vertices, each as an edge.
  template <bool out>
  class incident_iterator : public boost::iterator_facade<incident_iterator<out>, edge_descriptor,
                                                          boost::random_access_traversal_tag, edge_descriptor> {
   public:
    incident_iterator() = default;
    incident_iterator(adjacency_iterator far, vertex_descriptor self) : far_(far), self_(self) {}

   private:
    friend class boost::iterator_core_access;
    edge_descriptor dereference() const { return out ? edge_descriptor{self_, *far_} : edge_descriptor{*far_, self_}; }
    bool equal(const incident_iterator& other) const { return far_ == other.far_; }
    void increment() { ++far_; }
    void decrement() { --far_; }
    void advance(std::ptrdiff_t n) { far_ += n; }
    std::ptrdiff_t distance_to(const incident_iterator& other) const { return other.far_ - far_; }

    adjacency_iterator far_;
    vertex_descriptor self_ = 0;
  };
  using out_edge_iterator = incident_iterator<true>;
  using in_edge_iterator = incident_iterator<false>;
  using vertex_iterator = boost::counting_iterator<vertex_descriptor>;

  using directed_category = boost::bidirectional_tag;
  using edge_parallel_category = boost::disallow_parallel_edge_tag;
  struct traversal_category : boost::vertex_list_graph_tag,
                              boost::bidirectional_graph_tag,
                              boost::adjacency_graph_tag {};
  using vertices_size_type = std::uint32_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::uint32_t;
  using vertex_bundled = NodeProperties;
  static vertex_descriptor null_vertex() { return 0xFFFFFFFFu; }

  Network() = default;

  std::uint32_t object_count() const { return objects_; }
  /// Every edge is an input or an output of a unit.
  edges_size_type edge_count() const { return units_ == 0 ? 0 : unit_object_begin_[2 * units_]; }
  std::uint32_t unit_count() const { return units_; }
  vertex_descriptor object_vertex(std::size_t object) const { return static_cast<vertex_descriptor>(object); }
  vertex_descriptor motion_vertex(std::size_t unit) const { return static_cast<vertex_descriptor>(objects_ + unit); }
  bool is_motion(vertex_descriptor v) const { return v >= objects_; }
  /// The object or unit index of a vertex.
  std::uint32_t index_of(vertex_descriptor v) const { return is_motion(v) ? v - objects_ : v; }
  NodeProperties operator[](vertex_descriptor v) const {
    return {is_motion(v) ? NodeKind::motion : NodeKind::object, index_of(v)};
  }

  /// Out-edges lead from an object to its consumers' motions, from a motion to its outputs.
  std::pair<adjacency_iterator, adjacency_iterator> adjacent(vertex_descriptor v) const {
    return is_motion(v) ? ends(unit_objects_, unit_object_begin_, 2 * index_of(v) + 1, 0)
                        : ends(consumers_, consumer_begin_, v, objects_);
  }
  /// In-edges come to an object from its producers' motions, to a motion from its inputs.
  std::pair<adjacency_iterator, adjacency_iterator> inv_adjacent(vertex_descriptor v) const {
    return is_motion(v) ? ends(unit_objects_, unit_object_begin_, 2 * index_of(v), 0)
                        : ends(producers_, producer_begin_, v, objects_);
  }

 private:
  friend class Foon;

  struct Rows {
    const std::uint32_t *unit_object_begin, *unit_objects, *producer_begin, *producers, *consumer_begin, *consumers;
  };
  Network(std::uint32_t objects, std::uint32_t units, const Rows& rows)
      : objects_(objects),
        units_(units),
        unit_object_begin_(rows.unit_object_begin),
        unit_objects_(rows.unit_objects),
        producer_begin_(rows.producer_begin),
        producers_(rows.producers),
        consumer_begin_(rows.consumer_begin),
        consumers_(rows.consumers) {}

  static std::pair<adjacency_iterator, adjacency_iterator> ends(const std::uint32_t* list, const std::uint32_t* begin,
                                                                std::size_t row, std::uint32_t first) {
    return {adjacency_iterator(list + begin[row], first), adjacency_iterator(list + begin[row + 1], first)};
  }

  std::uint32_t objects_ = 0, units_ = 0;
  const std::uint32_t* unit_object_begin_ = nullptr;
  const std::uint32_t* unit_objects_ = nullptr;
  const std::uint32_t* producer_begin_ = nullptr;
  const std::uint32_t* producers_ = nullptr;
  const std::uint32_t* consumer_begin_ = nullptr;
  const std::uint32_t* consumers_ = nullptr;
};

// ---- Boost.Graph's interface (found by argument-dependent lookup) ----

inline std::pair<Network::vertex_iterator, Network::vertex_iterator> vertices(const Network& g) {
  return {Network::vertex_iterator(0), Network::vertex_iterator(g.object_count() + g.unit_count())};
}
inline Network::vertices_size_type num_vertices(const Network& g) {
  return g.object_count() + g.unit_count();
}
inline Network::edges_size_type num_edges(const Network& g) {
  return g.edge_count();
}
inline std::pair<Network::adjacency_iterator, Network::adjacency_iterator> adjacent_vertices(
    Network::vertex_descriptor v, const Network& g) {
  return g.adjacent(v);
}
inline std::pair<Network::adjacency_iterator, Network::adjacency_iterator> inv_adjacent_vertices(
    Network::vertex_descriptor v, const Network& g) {
  return g.inv_adjacent(v);
}
inline std::pair<Network::out_edge_iterator, Network::out_edge_iterator> out_edges(Network::vertex_descriptor v,
                                                                                   const Network& g) {
  const auto [begin, end] = g.adjacent(v);
  return {Network::out_edge_iterator(begin, v), Network::out_edge_iterator(end, v)};
}
inline std::pair<Network::in_edge_iterator, Network::in_edge_iterator> in_edges(Network::vertex_descriptor v,
                                                                                const Network& g) {
  const auto [begin, end] = g.inv_adjacent(v);
  return {Network::in_edge_iterator(begin, v), Network::in_edge_iterator(end, v)};
}
inline Network::degree_size_type out_degree(Network::vertex_descriptor v, const Network& g) {
  const auto [begin, end] = g.adjacent(v);
  return static_cast<Network::degree_size_type>(end - begin);
}
inline Network::degree_size_type in_degree(Network::vertex_descriptor v, const Network& g) {
  const auto [begin, end] = g.inv_adjacent(v);
  return static_cast<Network::degree_size_type>(end - begin);
}
inline Network::degree_size_type degree(Network::vertex_descriptor v, const Network& g) {
  return in_degree(v, g) + out_degree(v, g);
}
inline Network::vertex_descriptor source(const Network::edge_descriptor& e, const Network&) {
  return e.source;
}
inline Network::vertex_descriptor target(const Network::edge_descriptor& e, const Network&) {
  return e.target;
}

/// Vertices are their own index.
inline boost::typed_identity_property_map<Network::vertex_descriptor> get(boost::vertex_index_t, const Network&) {
  return {};
}
inline Network::vertex_descriptor get(boost::vertex_index_t, const Network&, Network::vertex_descriptor v) {
  return v;
}

}  // namespace foon

namespace boost {

template <>
struct property_map<foon::Network, vertex_index_t> {
  using type = typed_identity_property_map<foon::Network::vertex_descriptor>;
  using const_type = type;
};

}  // namespace boost
