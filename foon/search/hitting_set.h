#pragma once
/// The cheapest set of actions that holds at least one action of every landmark: an exact
/// depth-first branch and bound (minimal_tree.h says what it is for).

#include <optional>
#include <vector>

#include "foon/search/deadline.h"

namespace foon::search {

class HittingSetSearch {
 public:
  HittingSetSearch(std::size_t actions, const std::vector<double>& cost, Deadline& deadline);

  void add_landmark(std::vector<int> landmark);
  std::size_t landmark_count() const { return landmarks_.size(); }

  /// A cost known to be no more than the cheapest set's (the last answer, before a
  /// landmark was added): a set that costs it ends the next search.
  void set_floor(double floor) { floor_ = floor; }
  /// The cheapest set (as a flag per action) that hits every landmark and costs less than
  /// bound; nullopt when none does, or when the deadline passed (see timed_out()).
  std::optional<std::vector<char>> solve(double bound);
  bool timed_out() const { return timed_out_; }

 private:
  void search(double cost);
  /// Of the landmarks no chosen action hits, a greedy packing of pairwise disjoint ones:
  /// each costs at least its cheapest action still allowed.
  double lower_bound();
  void choose(int action, int delta);

  std::vector<double> cost_;
  Deadline& deadline_;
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
};

}  // namespace foon::search
