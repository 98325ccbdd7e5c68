#include "ltt/domains/gridworld/advice_map_teacher.h"

#include <numeric>

namespace ltt {

bool AdviceMapTeacher::ShouldAdvise(const AdviceContext& context, Rng& rng) {
  const bool advise = inner_.ShouldAdvise(context, rng);
  if (advise) ++counts_[static_cast<std::size_t>(CellIndex(env_.cell()))];
  return advise;
}

long AdviceMapTeacher::total() const { return std::accumulate(counts_.begin(), counts_.end(), 0L); }

}  // namespace ltt
