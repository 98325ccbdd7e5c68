#include "ltt/teach/teaching_state.h"

#include <algorithm>

#include "ltt/core/check.h"
#include "ltt/teach/budget_hat.h"

namespace ltt {

double MeanGapScale(std::span<const double> gaps) {
  double sum = 0.0;
  for (const double g : gaps) sum += g;
  return gaps.empty() || sum <= 0 ? 1.0 : sum / static_cast<double>(gaps.size());
}

void BuildTeachingState(const LearnedTeacherConfig& config, bool advised_last,
                        const AdviceContext& c, std::span<double> x) {
  const int n = config.state_size();
  LTT_DCHECK(x.size() == static_cast<std::size_t>(n));
  std::fill(x.begin(), x.end(), 0.0);
  std::size_t k = 0;
  x[k++] = advised_last ? 1.0 : 0.0;  // f1
  if (config.budget_size() > 0) {     // f2
    if (config.budget_tiles == 0) {
      x[k++] = static_cast<double>(c.budget_left) / config.budget;
    } else {
      const BudgetHat h = BudgetHatAt(c.budget_left, config.budget, config.budget_tiles);
      x[k + static_cast<std::size_t>(h.lower)] = 1.0 - h.upper_share;
      x[k + static_cast<std::size_t>(h.lower) + 1] = h.upper_share;
      k += static_cast<std::size_t>(config.budget_tiles) + 1;
    }
  }
  x[k++] = std::min(1.0, static_cast<double>(c.student_episode) / config.horizon);  // f3
  if (config.intention_known && config.intention_one_hot) {                         // f4
    if (c.intended) x[k + static_cast<std::size_t>(c.acting.action(*c.intended))] = 1.0;
    k += kMaxActions;
  } else if (config.intention_known) {
    x[k++] = c.intended && *c.intended != c.values.best ? 1.0 : 0.0;
  }
  if (config.gap_scale > 0) {
    x[k++] = c.values.gap / config.gap_scale;
    if (config.intention_known) {
      const int intended = c.intended.value_or(c.values.best);
      x[k++] = (c.values.q[static_cast<std::size_t>(c.values.best)] -
                c.values.q[static_cast<std::size_t>(intended)]) /
               config.gap_scale;
    }
  }
  if (config.acting_state) {
    const auto phi = c.acting.features(c.values.best);
    for (std::size_t i = 0; i < phi.size() && k < static_cast<std::size_t>(n); ++i) x[k++] = phi[i];
  }
}

}  // namespace ltt
