#include "ltt/domains/gridworld/value_iteration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ltt/core/error.h"
#include "ltt/domains/gridworld/gridworld_environment.h"

namespace ltt {
namespace {

using L = GridworldLayout;
constexpr int kMaxSweeps = 1000000;

double StateValue(const std::vector<double>& q, GridCell c) {
  if (IsTerminalCell(c)) return 0.0;
  const auto base = static_cast<std::size_t>(GridworldEnvironment::TableIndex(c, 0));
  return *std::max_element(q.begin() + static_cast<std::ptrdiff_t>(base),
                           q.begin() + static_cast<std::ptrdiff_t>(base + L::kNumActions));
}

}  // namespace

GridworldOptimum SolveGridworld(double slip, double gamma, double tolerance) {
  if (!(slip >= 0.0 && slip <= 1.0))
    throw Error("gridworld slip = " + std::to_string(slip) + ": expected a probability in [0, 1]");
  if (!(gamma >= 0.0 && gamma < 1.0))
    throw Error("gridworld value iteration gamma = " + std::to_string(gamma) +
                ": expected 0 <= gamma < 1 (the sweeps converge only with discounting)");
  if (!(tolerance > 0.0))
    throw Error("gridworld value iteration tolerance = " + std::to_string(tolerance) +
                ": expected a positive number");
  GridworldOptimum result;
  result.q.assign(GridworldEnvironment::kTableFeatures, 0.0);
  std::vector<double> next = result.q;
  const double slip_each = slip / L::kNumActions;
  for (;;) {
    double change = 0.0;
    for (int index = 0; index < L::kCells; ++index) {
      const GridCell s = CellAt(index);
      if (IsWall(s) || IsTerminalCell(s)) continue;
      // the value of each outcome direction, shared by the four actions
      double outcome[L::kNumActions];
      for (int d = 0; d < L::kNumActions; ++d) {
        const GridCell to = GridMove(s, d);
        outcome[d] = ArrivalReward(to) + gamma * StateValue(result.q, to);
      }
      double all = 0.0;
      for (double v : outcome) all += v;
      for (int a = 0; a < L::kNumActions; ++a) {
        const double q = (1.0 - slip) * outcome[a] + slip_each * all;
        const auto i = static_cast<std::size_t>(GridworldEnvironment::TableIndex(s, a));
        change = std::max(change, std::abs(q - result.q[i]));
        next[i] = q;
      }
    }
    result.q.swap(next);
    ++result.sweeps;
    result.last_change = change;
    if (change <= tolerance) break;
    // discounting shrinks the change by gamma per sweep; a tolerance below the rounding of
    // the values would never be met
    if (result.sweeps >= kMaxSweeps)
      throw Error("gridworld value iteration: no convergence to " + std::to_string(tolerance) +
                  " in " + std::to_string(kMaxSweeps) + " sweeps (the change is " +
                  std::to_string(change) + ")");
  }
  return result;
}

ActingPolicy MakeGridworldActingPolicy(double slip, double gamma) {
  LinearQ q(GridworldEnvironment::kTableFeatures, ValueForm{.bias = false, .initial_weight = 0.0});
  q.SetWeights(0.0, SolveGridworld(slip, gamma).q);
  return ActingPolicy(std::move(q), GridworldEnvironment::kTableView, gamma);
}

}  // namespace ltt
