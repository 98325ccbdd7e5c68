// The teaching state x of the linear and afterstate teaching values: the paper's
// S_T = <student state, b, Q_Sigma> through its features f1..f4,
//
//   x = [f1 advised at the last decision,
//        f2 budget left / B (or its hats, budget_hat.h; absent in the afterstate form,
//           whose value is tiled over the budget itself),
//        f3 student episode / H,
//        (f4, intention known: the announced action differs from a*, or it one-hot),
//        (gap / S, and with the intention known (Q(a*) - Q(intended)) / S),
//        phi_Sigma(s, a*)],
//
// a* the acting policy's greedy action and S the gap feature's scale.
#pragma once

#include <span>

#include "ltt/teach/teacher.h"
#include "ltt/teach/teaching_config.h"

namespace ltt {

// The gap feature's scale S when it is measured ("auto"): the mean of these gaps, so the
// feature is about 1 whatever the acting policy's Q-scale; 1 when there are none.
double MeanGapScale(std::span<const double> gaps);

// Writes x (config.state_size() values) for this decision.
void BuildTeachingState(const LearnedTeacherConfig& config, bool advised_last,
                        const AdviceContext& context, std::span<double> x);

}  // namespace ltt
