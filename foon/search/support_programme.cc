#include "foon/search/support_programme.h"

#include <coin/CbcModel.hpp>
#include <coin/CglClique.hpp>
#include <coin/CglGomory.hpp>
#include <coin/CglKnapsackCover.hpp>
#include <coin/CglProbing.hpp>
#include <coin/CoinError.hpp>
#include <coin/CoinPackedVector.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <numeric>
#include <stdexcept>

namespace foon::search {

namespace {
// Costs are sums of a few doubles: a set cheaper than another by less than this is not
// cheaper (as in hitting_set.cc), and the solver is asked for no less.
constexpr double epsilon = 1e-9;
}  // namespace

// Columns: an action's x (0 or 1: chosen), then a fact's f (made), then, with assists,
// an action's h (handed to a person). f and h need not be declared integers: with every x
// 0 or 1, a fact below 1 can support nothing, and the best h picks the costliest actions.
struct SupportProgramme::Model {
  OsiClpSolverInterface solver;
  int actions = 0;
};

SupportProgramme::SupportProgramme(std::size_t facts, const std::vector<std::vector<int>>& pre,
                                   const std::vector<std::vector<int>>& add, const std::vector<double>& cost,
                                   std::size_t assists) try
    : model_(std::make_unique<Model>()) {
  OsiClpSolverInterface& solver = model_->solver;
  solver.messageHandler()->setLogLevel(0);
  const int actions = static_cast<int>(cost.size());
  model_->actions = actions;
  const auto fact_column = [&](int fact) { return actions + fact; };
  const int columns = actions + static_cast<int>(facts) + (assists > 0 ? actions : 0);
  std::vector<double> lower(columns, 0.0), upper(columns, 1.0), objective(columns, 0.0);
  std::copy(cost.begin(), cost.end(), objective.begin());
  lower[fact_column(0)] = 1;  // the goal is made
  if (assists > 0) {
    for (int action = 0; action < actions; ++action) objective[actions + facts + action] = -cost[action];
  }
  CoinPackedMatrix rows(false, 0, 0);
  rows.setDimensions(0, columns);
  std::vector<double> row_lower, row_upper;
  const double infinity = solver.getInfinity();
  const auto add_row = [&](const std::vector<int>& indices, const std::vector<double>& values, double low,
                           double high) {
    rows.appendRow(static_cast<int>(indices.size()), indices.data(), values.data());
    row_lower.push_back(low);
    row_upper.push_back(high);
  };
  // A fact is made only by a chosen action that adds it: f - (sum of those x) <= 0.
  std::vector<std::vector<int>> makers(facts);
  for (int action = 0; action < actions; ++action) {
    for (const int fact : add[action]) makers[fact].push_back(action);
  }
  for (std::size_t fact = 0; fact < facts; ++fact) {
    std::vector<int> indices{fact_column(static_cast<int>(fact))};
    indices.insert(indices.end(), makers[fact].begin(), makers[fact].end());
    std::vector<double> values(indices.size(), -1.0);
    values[0] = 1.0;
    add_row(indices, values, -infinity, 0);
  }
  // A chosen action's facts are made: x - f <= 0 for each.
  for (int action = 0; action < actions; ++action) {
    for (const int fact : pre[action]) add_row({action, fact_column(fact)}, {1.0, -1.0}, -infinity, 0);
  }
  if (assists > 0) {  // h <= x, and at most `assists` handed over
    const int first_handed = actions + static_cast<int>(facts);
    std::vector<int> handed(actions);
    std::iota(handed.begin(), handed.end(), first_handed);
    for (int action = 0; action < actions; ++action) {
      add_row({first_handed + action, action}, {1.0, -1.0}, -infinity, 0);
    }
    add_row(handed, std::vector<double>(actions, 1.0), -infinity, static_cast<double>(assists));
  }
  solver.loadProblem(rows, lower.data(), upper.data(), objective.data(), row_lower.data(), row_upper.data());
  for (int action = 0; action < actions; ++action) solver.setInteger(action);
} catch (const CoinError& error) {  // CBC's own, not a std::exception
  throw std::runtime_error("CBC: " + error.message());
}

SupportProgramme::~SupportProgramme() = default;

void SupportProgramme::add_landmark(const std::vector<int>& landmark) {
  const std::vector<double> ones(landmark.size(), 1.0);
  model_->solver.addRow(CoinPackedVector(static_cast<int>(landmark.size()), landmark.data(), ones.data()), 1.0,
                        model_->solver.getInfinity());
}

SupportProgramme::Answer SupportProgramme::solve(double below, const Deadline& deadline) try {
  Answer answer;
  CbcModel model(model_->solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  // The cuts that CBC's own driver adds by default and that fit a covering problem; the
  // driver itself keeps state between calls and cannot run on two threads at once.
  CglProbing probing;
  probing.setUsingObjective(1);
  CglGomory gomory;
  CglKnapsackCover knapsack;
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  model.addCutGenerator(&probing, -1, "Probing");
  model.addCutGenerator(&gomory, -1, "Gomory");
  model.addCutGenerator(&knapsack, -1, "Knapsack");
  model.addCutGenerator(&clique, -1, "Clique");
  model.setCutoff(below - epsilon);
  model.setCutoffIncrement(epsilon);  // CBC raises it to 1 when every cost is whole
  model.setAllowableGap(epsilon);
  model.setAllowableFractionGap(0);
  model.setAllowablePercentageGap(0);
  model.setUseElapsedTime(true);
  if (const auto left = deadline.seconds_left()) {
    if (*left <= 0) return answer;
    model.setMaximumSeconds(*left);
  }
  model.branchAndBound();
  if (model.isSecondsLimitReached() || !(model.isProvenOptimal() || model.isProvenInfeasible())) {
    answer.lower_bound = model.getBestPossibleObjValue();
    return answer;
  }
  const double* solution = model.bestSolution();
  if (solution == nullptr) {
    answer.outcome = Answer::Outcome::none_cheaper;
    return answer;
  }
  answer.outcome = Answer::Outcome::found;
  answer.chosen.resize(model_->actions);
  for (int action = 0; action < model_->actions; ++action)
    answer.chosen[action] = static_cast<char>(solution[action] > 0.5);
  return answer;
} catch (const CoinError& error) {  // CBC's own, not a std::exception
  throw std::runtime_error("CBC: " + error.message());
}

}  // namespace foon::search
