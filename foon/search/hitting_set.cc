#include "foon/search/hitting_set.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace foon::search {

namespace {
// Costs are sums of a few doubles: two sums closer than this are equal.
constexpr double epsilon = 1e-9;
}  // namespace

HittingSetSearch::HittingSetSearch(std::size_t actions, const std::vector<double>& cost, Deadline& deadline,
                                   std::size_t assists)
    : cost_(cost),
      deadline_(deadline),
      assists_(assists),
      landmarks_of_(actions),
      chosen_(actions, 0),
      forbidden_(actions, 0),
      used_(actions, 0) {}

void HittingSetSearch::add_landmark(std::vector<int> landmark) {
  // Cheapest first: the branch that is tried first is the likeliest to be the best.
  std::sort(landmark.begin(), landmark.end(),
            [&](int a, int b) { return cost_[a] < cost_[b] || (cost_[a] == cost_[b] && a < b); });
  const int index = static_cast<int>(landmarks_.size());
  for (const int action : landmark) landmarks_of_[action].push_back(index);
  landmarks_.push_back(std::move(landmark));
  hits_.push_back(0);
}

void HittingSetSearch::choose(int action, int delta) {
  chosen_[action] = static_cast<char>(delta > 0);
  for (const int landmark : landmarks_of_[action]) hits_[landmark] += delta;
  if (delta > 0) {
    chosen_costs_.push_back(cost_[action]);
  } else {
    chosen_costs_.pop_back();  // choices are undone in the reverse order
  }
}

double sum_but_costliest(std::vector<double> costs, std::size_t handed) {
  double sum = 0;
  for (const double cost : costs) {
    if (cost == std::numeric_limits<double>::infinity()) return cost;  // no set at all
    sum += cost;
  }
  handed = std::min(handed, costs.size());
  std::partial_sort(costs.begin(), costs.begin() + static_cast<std::ptrdiff_t>(handed), costs.end(), std::greater<>());
  for (std::size_t i = 0; i < handed; ++i) sum -= costs[i];
  return std::max(sum, 0.0);
}

double HittingSetSearch::assisted_cost(const std::vector<double>& extra) const {
  std::vector<double> costs = chosen_costs_;
  costs.insert(costs.end(), extra.begin(), extra.end());
  return sum_but_costliest(std::move(costs), assists_);
}

std::optional<std::vector<char>> HittingSetSearch::solve(double bound) {
  by_size_.resize(landmarks_.size());
  for (std::size_t i = 0; i < by_size_.size(); ++i) by_size_[i] = static_cast<int>(i);
  std::stable_sort(by_size_.begin(), by_size_.end(),
                   [&](int a, int b) { return landmarks_[a].size() < landmarks_[b].size(); });
  best_.reset();
  best_cost_ = bound;
  timed_out_ = gave_up_ = false;
  search(0);
  return timed_out_ || gave_up_ ? std::nullopt : best_;
}

double HittingSetSearch::lower_bound(double cost) {
  ++stamp_;
  double bound = 0;
  bound_costs_.clear();
  for (const int landmark : by_size_) {
    if (hits_[landmark] > 0) continue;
    double cheapest = std::numeric_limits<double>::infinity();
    bool disjoint = true;
    for (const int action : landmarks_[landmark]) {
      if (forbidden_[action]) continue;
      if (used_[action] == stamp_) {
        disjoint = false;
        break;
      }
      cheapest = std::min(cheapest, cost_[action]);
    }
    if (!disjoint) continue;
    for (const int action : landmarks_[landmark]) used_[action] = stamp_;
    bound += cheapest;  // infinite when every action of it is forbidden: no set below
    bound_costs_.push_back(cheapest);
  }
  // With assists, each packed landmark adds an action that costs at least its cheapest,
  // and the costliest of all may be handed over: all but the largest of those costs.
  return assists_ == 0 ? cost + bound : assisted_cost(bound_costs_);
}

void HittingSetSearch::search(double cost) {
  if (best_ && best_cost_ <= floor_ + epsilon) return;  // as cheap as can be
  if (timed_out_ || gave_up_) return;
  if (deadline_.passed()) {
    timed_out_ = true;
    return;
  }
  if (nodes_left_ == 0) {
    gave_up_ = true;
    return;
  }
  --nodes_left_;
  // Branch on the landmark not yet hit with the fewest actions still allowed.
  int branch = -1;
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (const int landmark : by_size_) {
    if (hits_[landmark] > 0) continue;
    std::size_t allowed = 0;
    for (const int action : landmarks_[landmark]) allowed += !forbidden_[action];
    if (allowed < fewest) {
      fewest = allowed;
      branch = landmark;
    }
    if (allowed <= 1) break;
  }
  if (branch < 0) {  // every landmark is hit
    if (assists_ > 0) cost = assisted_cost({});
    if (cost < best_cost_ - epsilon) {
      best_cost_ = cost;
      best_ = chosen_;
    }
    return;
  }
  if (lower_bound(cost) >= best_cost_ - epsilon) return;
  // Each action of the landmark in turn; once tried, it is forbidden in the branches after
  // it, so that no set is looked at twice.
  std::vector<int> tried;
  for (const int action : landmarks_[branch]) {
    if (forbidden_[action]) continue;
    const double with_it = assists_ == 0 ? cost + cost_[action] : assisted_cost({cost_[action]});
    if (with_it < best_cost_ - epsilon) {
      choose(action, +1);
      search(cost + cost_[action]);
      choose(action, -1);
      if (timed_out_ || gave_up_) break;
    }
    forbidden_[action] = 1;
    tried.push_back(action);
  }
  for (const int action : tried) forbidden_[action] = 0;
}

}  // namespace foon::search
