#include "ltt/run/trial_spec.h"

#include "ltt/core/error.h"

namespace ltt {
void ThrowProblems(const std::vector<std::string>& problems) {
  if (problems.empty()) return;
  std::string text;
  for (const std::string& p : problems) text += (text.empty() ? "" : "\n") + p;
  throw Error(text);
}

std::vector<std::string> TrialSpec::Problems() const {
  std::vector<std::string> out;
  if (!domain) out.push_back(std::string("trial: ") + kNoDomainGiven);
  if (budget < 0) out.push_back("budget " + std::to_string(budget) + ": expected >= 0");
  if (protocol.episodes < 1)
    out.push_back("protocol episodes " + std::to_string(protocol.episodes) + ": expected >= 1");
  if (protocol.eval_every < 0)
    out.push_back("protocol eval_every " + std::to_string(protocol.eval_every) +
                  ": expected >= 0 (0: no evaluation)");
  if (protocol.eval_every > 0 && protocol.eval_games < 1)
    out.push_back("protocol eval_games " + std::to_string(protocol.eval_games) + ": expected >= 1");
  // recording the gaps needs the acting policy even when no advice is given
  if (gaps && !acting) out.push_back("recording the gaps needs an acting policy");
  return out;
}

void TrialSpec::Validate() const { ThrowProblems(Problems()); }

TeachingSetup TrialSpec::Setup() const {
  TeachingSetup s;
  s.protocol = protocol;
  s.budget = budget;
  s.intention_known = IsKnown(intention);
  s.gaps = gaps;
  return s;
}

}  // namespace ltt
