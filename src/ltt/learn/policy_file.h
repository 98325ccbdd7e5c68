// Learner policy files. The project's own format is versioned text that records how the
// weights came about; the reference's plain format (bias, then one weight per line) is
// read too. Format (one "key value" per line, '#' comments, weights last):
//
//   ltt-policy 1
//   domain mountain-car        optional, Pac-Man when absent (then written only for others)
//   features custom            a view of the domain
//   algorithm q                sarsa | q | r | unknown
//   alpha 0.001  epsilon 0.05  gamma 0.999  lambda 0  beta 0.0001  rho 0   (one per line)
//   episodes 1000              training episodes behind the weights
//   seed 7
//   command ltt train ...      how to regenerate the file
//   eval_games 500             optional, together: the mean score of a greedy evaluation
//   eval_mean 3603.25            (what `ltt run` selects the best of several instances by)
//   bias -12.25
//   weights 7                  then exactly that many lines, one weight each
//   end                        (a truncated file has no end line)
// The framing is core/line_file.h's. What a file's domain says (its views and their sizes,
// and the view of a plain file, which names none) is checked against the domain when the
// reader is given it, and otherwise where the policy is used (CheckPolicyFits).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ltt/core/line_file.h"
#include "ltt/learn/domain.h"
#include "ltt/learn/learner.h"

namespace ltt {

struct Policy {
  std::string domain = kDomainOfUnnamedFiles;  // the registry's name of the file's domain
  std::string features;                        // the domain's feature view
  std::string algorithm = "unknown";
  LearnerParams params;
  double rho = 0.0;
  long episodes = 0;
  std::uint64_t seed = 0;
  std::string command;
  long eval_games = 0;     // games behind eval_mean; 0: not recorded
  double eval_mean = 0.0;  // mean score of eval_games greedy games
  double bias = 0.0;
  std::vector<double> weights;
  bool plain_format = false;  // read from a reference plain file

  // Fills a learner's value function (and rho) with these weights.
  void ApplyTo(Learner& learner) const;
  static Policy FromLearner(const Learner& learner, const std::string& features);
};

// Reads either format. `expected_features`, when given, must match. With `domains`, a file
// whose domain they find is checked against it as it is read: its view is one of the
// domain's and its weights that view's size, and a plain file's view is the one the domain
// gives its weight count (Domain::PlainFileView). A plain file without `domains` is refused:
// only its domain knows its view. Errors name file and line.
Policy ReadPolicy(const std::string& path, const std::optional<std::string>& expected_features = {},
                  const FileDomainLookup& domains = {});
Policy ParsePolicy(const std::string& text, const std::string& source,
                   const std::optional<std::string>& expected_features = {},
                   const FileDomainLookup& domains = {});
std::string FormatPolicy(const Policy& policy);
// Writes through a temporary file and a rename, so a failed write leaves no partial file.
void WritePolicy(const std::string& path, const Policy& policy);

}  // namespace ltt
