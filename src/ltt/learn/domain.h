// A domain: what the registry knows of a task before any episode runs. It names its
// feature views and their sizes, makes environments over the views asked for, and says how
// a student on it starts (learner parameters, value-function form) and how the progress of
// a student is turned into the reward of Zimmer's learned teacher. Pac-Man, Mountain Car
// and the gridworld implement it; the runner, the CLI and the learned teachers see nothing
// else of a domain.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/learn/environment.h"
#include "ltt/learn/learner.h"
#include "ltt/learn/linear_q.h"

namespace ltt {

struct ViewInfo {
  std::string name;
  int features = 0;     // the size of a feature row
  bool sparse = false;  // binary sparse rows (a tile coding, a table): no dense reads
  std::string summary;
};

class Domain {
 public:
  virtual ~Domain() = default;
  virtual std::string name() const = 0;
  virtual const std::vector<ViewInfo>& views() const = 0;
  virtual std::string default_view() const = 0;
  // Decisions after which an episode is cut off.
  virtual int episode_limit() const = 0;
  // An environment whose view i is views[i] (names from views(); repeats are not allowed).
  virtual std::unique_ptr<Environment> MakeEnvironment(
      const std::vector<std::string>& views) const = 0;

  // The learner parameters a student of this algorithm starts from when a spec does not
  // say otherwise, and the form of its value function on `view`.
  virtual LearnerParams StudentParams(const std::string& algorithm) const {
    // the reference code's defaults for its three algorithms; a learner added since starts
    // from the plain defaults and says its own through the spec
    if (algorithm == "sarsa" || algorithm == "q" || algorithm == "r")
      return LearnerParams::Defaults(algorithm);
    return LearnerParams{};
  }
  virtual ValueForm StudentValueForm(const std::string& /*view*/) const { return {}; }
  // The student a teaching run trains when none is named (a student spec, student_spec.h).
  virtual std::string default_student() const { return "sarsa:" + default_view(); }
  // The learner parameters an acting policy of this algorithm is trained with when an
  // experiment does not say: by default a student's.
  virtual LearnerParams ActingParams(const std::string& algorithm) const {
    return StudentParams(algorithm);
  }

  // Zimmer's teacher is rewarded with the student's progress: what one student step adds,
  // and what the end of a student episode with this score adds, given the mean score of the
  // previous episodes when there were any.
  virtual double ZimmerStepReward(double student_reward) const = 0;
  virtual double ZimmerEpisodeReward(double score, const double* recent_mean) const = 0;

  // The view of a policy file in the reference's plain format (the bias, then one weight a
  // line), which names no view, from its number of weights: "" when this domain reads no such
  // files (the default) or none of that size. Files without a domain line are Pac-Man's.
  virtual std::string PlainFileView(std::size_t /*weights*/) const { return ""; }
  // Whether the views are the same whatever the domain's parameters: then a file that names
  // this domain is checked against its views when it is read (FileDomains in the registry).
  virtual bool views_fixed() const { return false; }

  // The view with this name, or null.
  const ViewInfo* FindView(const std::string& view) const {
    for (const ViewInfo& v : views())
      if (v.name == view) return &v;
    return nullptr;
  }
};

}  // namespace ltt

#include <functional>

#include "ltt/core/param_schema.h"

namespace ltt {

// The domain a file (a policy file) names, found by its name as the file is read: the
// registry's FileDomains() finds those whose views are fixed (Domain::views_fixed); null when
// the file's views wait for the domain it is used on.
using FileDomainLookup = std::function<std::shared_ptr<const Domain>(const std::string& name)>;

// What the registry holds of one domain: its name, a line for help texts, its parameters
// and its factory. Each domain defines its entry in its own source file.
struct DomainEntry {
  std::string name;
  std::string summary;
  // what an episode's score counts, for axis labels ("game points"); "return" when the
  // domain does not say
  std::string score_unit = "return";
  ParamSchema params;
  std::function<std::unique_ptr<Domain>(const ParamValues& params)> make;
};

}  // namespace ltt
