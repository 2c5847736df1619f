#pragma once
/// The cheapest set of actions that holds at least one action of every landmark: an exact
/// depth-first branch and bound (minimal_tree.h says what it is for). A set's cost is the
/// sum of its actions' costs but the `assists` costliest, which a person takes over: with
/// none, a plain sum.

#include <optional>
#include <vector>

#include "foon/search/deadline.h"

namespace foon::search {

/// The sum of the costs but the `handed` largest (a person takes those steps over).
double sum_but_costliest(std::vector<double> costs, std::size_t handed);

class HittingSetSearch {
 public:
  HittingSetSearch(std::size_t actions, const std::vector<double>& cost, Deadline& deadline, std::size_t assists = 0);

  void add_landmark(std::vector<int> landmark);
  std::size_t landmark_count() const { return landmarks_.size(); }
  const std::vector<std::vector<int>>& landmarks() const { return landmarks_; }

  /// The search nodes that every solve from now on may take together: once they are spent,
  /// a solve stops and gave_up() says so (0: no such limit).
  void set_node_budget(std::size_t nodes) { nodes_left_ = nodes == 0 ? std::size_t(-1) : nodes; }

  /// A cost known to be no more than the cheapest set's (the last answer, before a
  /// landmark was added): a set that costs it ends the next search.
  void set_floor(double floor) { floor_ = floor; }
  /// The cheapest set (as a flag per action) that hits every landmark and costs less than
  /// bound; nullopt when none does, or when the deadline passed or the node budget was
  /// spent first (see timed_out() and gave_up()).
  std::optional<std::vector<char>> solve(double bound);
  bool timed_out() const { return timed_out_; }
  bool gave_up() const { return gave_up_; }

 private:
  /// The cost of chosen_costs_ and the extra costs: all but the assists_ largest.
  double assisted_cost(const std::vector<double>& extra) const;
  void search(double cost);
  /// Of the landmarks no chosen action hits, a greedy packing of pairwise disjoint ones:
  /// each costs at least its cheapest action still allowed.
  double lower_bound(double cost);
  void choose(int action, int delta);

  std::vector<double> cost_;
  Deadline& deadline_;
  std::size_t assists_ = 0;
  std::vector<double> chosen_costs_;  // of the chosen actions, in the order chosen
  std::vector<double> bound_costs_;   // lower_bound's cheapest action of each landmark packed
  std::vector<std::vector<int>> landmarks_;
  std::vector<std::vector<int>> landmarks_of_;  // action -> the landmarks holding it
  std::vector<int> hits_;                       // landmark -> chosen actions in it
  std::vector<char> chosen_, forbidden_;
  std::vector<unsigned> used_;  // lower_bound's marks, by stamp
  unsigned stamp_ = 0;
  std::vector<int> by_size_;  // landmarks, smallest first
  std::optional<std::vector<char>> best_;
  double best_cost_ = 0;
  double floor_ = 0;
  bool timed_out_ = false;
  bool gave_up_ = false;
  std::size_t nodes_left_ = std::size_t(-1);
};

}  // namespace foon::search
