#pragma once
/// The cheapest set of actions that is closed under support and hits every landmark, as an
/// integer programme solved by COIN-OR CBC: the exact search minimal_tree.h falls back on
/// when the hitting sets alone would take too many landmarks, or too long, to prove.
///
/// It is the integer programme of the delete-free task of Imai and Fukunaga ("On a
/// practical, integer-linear programming model for delete-free tasks and its use as a
/// heuristic for cost-optimal planning", JAIR 2015) without its time variables: an action
/// chosen needs each of its facts made by a chosen action, and the goal must be made.
/// Every tree is such a set, so the cheapest set costs no more than the cheapest tree; but
/// a set may make its facts in a loop (each needing the next), which no order executes.
/// A landmark that the set does not hit (minimal_tree.cc finds one) rules such a loop out,
/// as the ordering constraints would, only where it occurs: the loop of minimal_tree.h then
/// goes on as with the hitting sets, whose landmarks this programme starts with.

#include <cstddef>
#include <memory>
#include <vector>

#include "foon/search/deadline.h"

namespace foon::search {

class SupportProgramme {
 public:
  /// Facts and actions are numbered from 0, fact 0 the goal; pre and add give each action's
  /// facts (those of the kitchen left out); cost is each action's, never negative. With
  /// assists, a set costs the sum of its actions' costs but the `assists` costliest.
  SupportProgramme(std::size_t facts, const std::vector<std::vector<int>>& pre,
                   const std::vector<std::vector<int>>& add, const std::vector<double>& cost, std::size_t assists = 0);
  ~SupportProgramme();
  SupportProgramme(const SupportProgramme&) = delete;
  SupportProgramme& operator=(const SupportProgramme&) = delete;

  /// Every set from now on holds at least one of these actions.
  void add_landmark(const std::vector<int>& landmark);

  struct Answer {
    enum class Outcome {
      found,         ///< chosen is the cheapest set, and it costs less than the bound given
      none_cheaper,  ///< every set costs the bound given or more
      timed_out,     ///< the deadline passed first
    };
    Outcome outcome = Outcome::timed_out;
    std::vector<char> chosen;  ///< a flag per action
    /// timed_out: no set costs less than this (what the solver had proved by then).
    double lower_bound = 0;
  };
  /// The cheapest set that costs less than `below`.
  Answer solve(double below, const Deadline& deadline);

 private:
  struct Model;
  std::unique_ptr<Model> model_;
};

}  // namespace foon::search
