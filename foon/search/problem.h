#pragma once
/// What task-tree retrieval searches in, and the conventions every search shares.
///
/// Retrieval compares objects in the FOON's own object model (own_object_model in
/// formats.h): the course's for the course's FOON, the lab's level 3 for the lab's, in which
/// a kitchen's objects are found as kitchen_match.h says. A search walks
/// the FOON's network through Boost.Graph (network.h: the index's own arrays, a pack
/// file's mapped as they are), filtered by the utensil rule; nothing of the FOON is copied.

#include <algorithm>
#include <boost/graph/filtered_graph.hpp>
#include <cstdint>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "foon/core/foon.h"
#include "foon/core/identity.h"

namespace foon::search {

class Problem;

/// The edges a search walks: every edge of the FOON's network but an input that the
/// utensil rule leaves out (Problem::explored_inputs).
struct UtensilRule {
  const Problem* problem = nullptr;
  bool operator()(const Network::edge_descriptor& edge) const;
};

/// The network a search walks, through Boost.Graph: the FOON's, filtered by the utensil rule.
using SearchGraph = boost::filtered_graph<Network, UtensilRule>;

/// The object or unit indices at the far ends of a range of a vertex's edges: their
/// sources (for in-edges) or their targets (for out-edges). Walks the edges lazily.
template <class EdgeIterator, bool sources>
class FarEnds {
 public:
  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = std::size_t;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = std::size_t;
    iterator() = default;
    iterator(EdgeIterator at, std::uint32_t first) : at_(at), first_(first) {}
    std::size_t operator*() const {
      const Network::edge_descriptor edge = *at_;
      return (sources ? edge.source : edge.target) - first_;
    }
    iterator& operator++() {
      ++at_;
      return *this;
    }
    iterator operator++(int) {
      iterator before = *this;
      ++at_;
      return before;
    }
    friend bool operator==(const iterator& a, const iterator& b) { return a.at_ == b.at_; }

   private:
    EdgeIterator at_{};
    std::uint32_t first_ = 0;
  };

  /// `first`: the vertex of object or unit 0 at the far end (network.h numbers objects,
  /// then motions).
  FarEnds(std::pair<EdgeIterator, EdgeIterator> edges, std::uint32_t first)
      : begin_(edges.first, first), end_(edges.second, first) {}
  iterator begin() const { return begin_; }
  iterator end() const { return end_; }
  bool empty() const { return begin_ == end_; }
  std::size_t size() const { return static_cast<std::size_t>(std::distance(begin_, end_)); }
  std::size_t front() const { return *begin_; }
  /// The i-th, counted from the first: linear, for the few edges a vertex has.
  std::size_t operator[](std::size_t i) const { return *std::next(begin_, static_cast<std::ptrdiff_t>(i)); }

 private:
  iterator begin_, end_;
};
/// Units or objects at the source end of in-edges: an object's producers, a unit's inputs.
using Sources = FarEnds<SearchGraph::in_edge_iterator, true>;
/// Units or objects at the target end of out-edges: an object's consumers, a unit's outputs.
using Targets = FarEnds<SearchGraph::out_edge_iterator, false>;

/// What a search needs to know of a FOON, a kitchen and the rates. Made once, it is never
/// changed: any number of threads may search it at once (and the Foon it reads).
class Problem {
 public:
  Problem(const Foon& foon, const std::vector<AssignmentObject>& kitchen, const std::set<std::string>& utensils,
          const std::map<std::string, double>& motion_rates);
  // The search graph refers to the network held here.
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;

  const Foon& foon() const { return foon_; }
  /// The FOON's network, and the one the searches walk (the utensil rule applied).
  const Network& network() const { return network_; }
  const SearchGraph& graph() const { return graph_; }

  bool in_kitchen(std::size_t object) const { return in_kitchen_[object] != 0; }
  /// No state, no ingredient, no container (like "knife"): a tool, which nothing produces.
  bool bare(std::size_t object) const { return bare_[object] != 0; }

  /// The units that output the object, in FOON order; none for a bare object.
  Sources producers(std::size_t object) const {
    const auto edges = in_edges(network_.object_vertex(object), graph_);
    return {bare(object) ? std::make_pair(edges.second, edges.second) : edges, network_.object_count()};
  }
  /// The unit's inputs but those of the utensil rule: an input whose label is a utensil
  /// and that holds exactly one ingredient X is skipped when another input of the same
  /// unit is X inside that utensil ("bowl contains {onion}" beside "onion in [bowl]").
  Sources explored_inputs(std::size_t unit) const { return {in_edges(network_.motion_vertex(unit), graph_), 0}; }
  /// The units that have the object among their explored inputs.
  Targets explored_consumers(std::size_t object) const {
    return {out_edges(network_.object_vertex(object), graph_), network_.object_count()};
  }
  /// The distinct objects the unit makes.
  Targets outputs(std::size_t unit) const { return {out_edges(network_.motion_vertex(unit), graph_), 0}; }
  /// How many explored inputs the unit has (explored_inputs(unit).size(), without walking them).
  std::size_t explored_input_count(std::size_t unit) const { return explored_input_count_[unit]; }
  /// All inputs of the unit, before the utensil rule.
  std::size_t input_count(std::size_t unit) const { return in_degree(network_.motion_vertex(unit), network_); }

  /// The unit's success rate: its own (an M line's rate, FGA's weight_success, an
  /// annotation's success_rate) if it has one, else its motion's (motion.txt), else 0; 1
  /// for a step a person does.
  double success_rate(std::size_t unit) const { return motion_rates_[foon_.unit_record(unit).motion]; }
  /// The unit is marked as a person's step (actor "human"): it needs no robot, nor an assist.
  bool by_human(std::size_t unit) const { return by_human_[foon_.unit_record(unit).motion] != 0; }
  /// For each unit, whether the kitchen can reach it: every explored input is in the
  /// kitchen or made by a unit it reaches.
  const std::vector<char>& reachable_units() const { return reachable_; }

  /// Whether the search graph keeps an edge of the network (UtensilRule).
  bool keeps(const Network::edge_descriptor& edge) const {
    if (skip_begin_.empty() || !network_.is_motion(edge.target)) return true;  // outputs are never skipped
    const std::uint32_t unit = network_.index_of(edge.target);
    for (std::uint32_t i = skip_begin_[unit]; i < skip_begin_[unit + 1]; ++i) {
      if (skipped_objects_[i] == edge.source) return false;
    }
    return true;
  }

 private:
  void apply_utensil_rule(const std::set<std::string>& utensils);

  const Foon& foon_;
  Network network_;
  SearchGraph graph_;
  std::vector<char> in_kitchen_, bare_;
  std::vector<double> motion_rates_;  // by motion node
  std::vector<char> by_human_;        // by motion node
  // The inputs the utensil rule skips: unit u's are skipped_objects_[skip_begin_[u] ..
  // skip_begin_[u + 1]); both empty when it skips none.
  std::vector<std::uint32_t> skip_begin_, skipped_objects_;
  std::vector<std::uint32_t> explored_input_count_;  // by unit
  std::vector<char> reachable_;
};

inline bool UtensilRule::operator()(const Network::edge_descriptor& edge) const {
  return problem->keeps(edge);
}

}  // namespace foon::search
