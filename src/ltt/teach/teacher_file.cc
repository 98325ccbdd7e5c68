#include "ltt/teach/teacher_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/number.h"
#include "ltt/core/text_file.h"
#include "ltt/domains/pacman/features/feature_set.h"

namespace ltt {
namespace {

[[noreturn]] void Fail(const std::string& source, int line, const std::string& what) {
  FailAt(source, line, what);
}

double Number(const std::string& source, int line, const std::string& key, const std::string& v) {
  return ParseFiniteNumber(source, line, key, v);
}

int WholeNumber(const std::string& source, int line, const std::string& key, const std::string& v,
                int lo) {
  const double x = Number(source, line, key, v);
  if (x != std::floor(x) || x < lo || x > 1e9)
    Fail(source, line, key + " '" + v + "': expected a whole number >= " + std::to_string(lo));
  return static_cast<int>(x);
}

}  // namespace

std::unique_ptr<LearnedTeacher> TeacherFile::MakeTeacher() const {
  std::unique_ptr<LearnedTeacher> teacher = MakeLearnedTeacher(config);
  teacher->SetWeights(bias, weights);
  teacher->SetTraining(false, 0.0);
  return teacher;
}

TeacherFile TeacherFile::FromTeacher(const LearnedTeacher& teacher,
                                     const std::string& acting_features) {
  TeacherFile f;
  f.config = teacher.config();
  f.acting_features = acting_features;
  f.bias = teacher.bias();
  const auto weights = teacher.weights();
  f.weights.assign(weights.begin(), weights.end());
  return f;
}

TeacherFile ParseTeacherFile(const std::string& text, const std::string& source) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (lines.empty() || Trim(lines[0]) != "ltt-teacher 1")
    Fail(
        source, 1,
        "expected 'ltt-teacher 1' on the first line (not a teacher file, or a newer ltt wrote it)");
  TeacherFile f;
  bool have_kind = false, have_bias = false, ended = false;
  long weight_count = -1;
  std::map<std::string, int> seen;  // key -> the line it was first given on
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::string t = Trim(lines[i]);
    if (t.empty() || t[0] == '#') continue;
    if (ended) Fail(source, line, "text after 'end'");
    const auto space = t.find_first_of(" \t");
    const std::string key = t.substr(0, space);
    const std::string v = space == std::string::npos ? "" : Trim(t.substr(space));
    if (const auto [it, fresh] = seen.emplace(key, line); !fresh)
      Fail(source, line,
           "'" + Shorten(key) + "' given twice (first on line " + std::to_string(it->second) +
               "): expected each key once");
    if (key == "kind") {
      try {
        f.config.kind = ParseTeacherKind(v);
      } catch (const Error& e) {
        Fail(source, line, e.what());
      }
      have_kind = true;
    } else if (key == "intention") {
      if (v != "known" && v != "unknown")
        Fail(source, line, "intention '" + v + "': expected known or unknown");
      f.config.intention_known = v == "known";
    } else if (key == "budget") {
      f.config.budget = WholeNumber(source, line, key, v, 1);
    } else if (key == "horizon") {
      f.config.horizon = WholeNumber(source, line, key, v, 1);
    } else if (key == "domain") {
      if (v.empty() || v.size() > 64 || v.find_first_of(" \t") != std::string::npos)
        Fail(source, line, "domain '" + Shorten(v) + "': expected a domain name");
      f.domain = v;
    } else if (key == "acting-features") {
      if (f.domain == "pacman" && v != "custom" && v != "depth")
        Fail(source, line, "acting-features '" + Shorten(v) + "': expected custom or depth");
      if (v.empty() || v.size() > 64)
        Fail(source, line, "acting-features '" + Shorten(v) + "': expected a feature view name");
      f.acting_features = v;
    } else if (key == "acting-size") {
      f.config.acting_features = WholeNumber(source, line, key, v, 1);
    } else if (key == "alpha") {
      f.config.params.alpha = Number(source, line, key, v);
    } else if (key == "lambda") {
      f.config.params.lambda = Number(source, line, key, v);
    } else if (key == "gamma") {
      f.config.params.gamma = Number(source, line, key, v);
    } else if (key == "gap-feature") {
      f.config.gap_scale = Number(source, line, key, v);
    } else if (key == "acting-state") {
      if (v != "yes" && v != "no")
        Fail(source, line, "acting-state '" + v + "': expected yes or no");
      f.config.acting_state = v == "yes";
    } else if (key == "budget-feature") {
      if (v != "yes" && v != "no")
        Fail(source, line, "budget-feature '" + v + "': expected yes or no");
      f.config.budget_feature = v == "yes";
    } else if (key == "intention-feature") {
      if (v != "indicator" && v != "one-hot")
        Fail(source, line, "intention-feature '" + v + "': expected indicator or one-hot");
      f.config.intention_one_hot = v == "one-hot";
    } else if (key == "budget-tiles") {
      f.config.budget_tiles = WholeNumber(source, line, key, v, 0);
      if (f.config.budget_tiles > kMaxBudgetTiles)
        Fail(source, line,
             "budget-tiles " + v + ": expected 0.." + std::to_string(kMaxBudgetTiles));
    } else if (key == "value-form") {
      try {
        f.config.value_form = ParseTeachingValueForm(v);
      } catch (const Error& e) {
        Fail(source, line, e.what());
      }
    } else if (key == "tilings") {
      f.config.tilings = WholeNumber(source, line, key, v, 1);
    } else if (key == "episode-bins") {
      f.config.episode_bins = WholeNumber(source, line, key, v, 1);
    } else if (key == "advice-bins") {
      f.config.advice_bins = WholeNumber(source, line, key, v, 1);
    } else if (key == "tiling-seed") {
      char* end = nullptr;
      errno = 0;
      f.config.tiling_seed = std::strtoull(v.c_str(), &end, 10);
      if (!IsStrictInteger(v, false) || *end != '\0' || errno == ERANGE)
        Fail(source, line,
             "tiling-seed '" + Shorten(v) + "': expected a whole number in 0..2^64-1");
    } else if (key == "acting-sparse") {
      if (v != "yes" && v != "no")
        Fail(source, line, "acting-sparse '" + v + "': expected yes or no");
      f.config.acting_sparse = v == "yes";
    } else if (key == "epsilon") {
      f.config.params.epsilon = Number(source, line, key, v);
    } else if (key == "keep-best") {
      if (v != "yes" && v != "no") Fail(source, line, "keep-best '" + v + "': expected yes or no");
      f.config.keep_best = v == "yes";
    } else if (key == "sessions") {
      f.sessions = WholeNumber(source, line, key, v, 0);
    } else if (key == "seed") {
      char* end = nullptr;
      errno = 0;
      f.seed = std::strtoull(v.c_str(), &end, 10);
      if (!IsStrictInteger(v, false) || *end != '\0' || errno == ERANGE)
        Fail(source, line, "seed '" + Shorten(v) + "': expected a whole number in 0..2^64-1");
    } else if (key == "command") {
      f.command = v;
    } else if (key == "session-episodes") {
      f.mean_session_episodes = Number(source, line, key, v);
    } else if (key == "budget-finish") {
      f.mean_budget_finish = Number(source, line, key, v);
    } else if (key == "validation") {
      std::istringstream scores(v);
      for (std::string part; scores >> part;)
        f.validation_scores.push_back(Number(source, line, key, part));
      if (f.validation_scores.empty() || f.validation_scores.size() > 1000)
        Fail(source, line, "validation: expected 1 to 1000 scores");
    } else if (key == "chosen") {
      f.chosen = WholeNumber(source, line, key, v, 0);
    } else if (key == "bias") {
      f.bias = ParseWeight(source, line, key, v);
      have_bias = true;
    } else if (key == "weights") {
      weight_count = WholeNumber(source, line, key, v, 0);
      for (long k = 0; k < weight_count; ++k) {
        if (++i >= lines.size())
          Fail(source, static_cast<int>(lines.size()),
               "file ends after " + std::to_string(k) + " of " + std::to_string(weight_count) +
                   " weights (truncated?)");
        f.weights.push_back(ParseWeight(source, static_cast<int>(i) + 1,
                                        "weight " + std::to_string(k + 1), Trim(lines[i])));
      }
    } else if (key == "end") {
      ended = true;
    } else {
      Fail(source, line, "unknown key '" + key + "'");
    }
  }
  const int last = static_cast<int>(lines.size());
  if (!have_kind) Fail(source, last, "no 'kind' line");
  if (!have_bias || weight_count < 0) Fail(source, last, "no 'bias' or 'weights' line");
  if (!ended) Fail(source, last, "no 'end' line (truncated file?)");
  try {
    f.config.Validate();
  } catch (const Error& e) {
    Fail(source, last, e.what());
  }
  if (!f.validation_scores.empty() && f.chosen >= static_cast<int>(f.validation_scores.size()))
    Fail(source, last,
         "chosen " + std::to_string(f.chosen) + ": expected below the " +
             std::to_string(f.validation_scores.size()) + " validation scores");
  if (static_cast<int>(f.weights.size()) != f.config.num_weights())
    Fail(source, last,
         std::to_string(f.weights.size()) + " weights, expected " +
             std::to_string(f.config.num_weights()) + " for this kind, intention and acting size");
  // Pac-Man's sizes are known here; other domains' are checked against the domain when used
  if (f.domain == "pacman" && f.config.acting_features != FeatureSetSize(f.acting_features))
    Fail(source, last,
         "acting-size " + std::to_string(f.config.acting_features) +
             " does not match acting-features " + f.acting_features + " (" +
             std::to_string(FeatureSetSize(f.acting_features)) + " features)");
  return f;
}

TeacherFile ReadTeacherFile(const std::string& path) {
  return ParseTeacherFile(ReadTextFile(path, "teacher file"), path);
}

std::string FormatTeacherFile(const TeacherFile& f) {
  const auto num = ExactNumber;
  std::ostringstream out;
  out << "ltt-teacher 1\n";
  if (f.domain != "pacman") out << "domain " << f.domain << "\n";
  out << "kind " << TeacherKindName(f.config.kind) << "\n"
      << "intention " << (f.config.intention_known ? "known" : "unknown") << "\n"
      << "budget " << f.config.budget << "\n"
      << "horizon " << f.config.horizon << "\n"
      << "acting-features " << f.acting_features << "\n"
      << "acting-size " << f.config.acting_features << "\n"
      << "alpha " << num(f.config.params.alpha) << "\n"
      << "lambda " << num(f.config.params.lambda) << "\n"
      << "gamma " << num(f.config.params.gamma) << "\n";
  // written only when they differ from the paper's teaching state, so such files stay as
  // they were and older ltt versions still read them
  if (f.config.gap_scale > 0) out << "gap-feature " << num(f.config.gap_scale) << "\n";
  if (!f.config.acting_state) out << "acting-state no\n";
  if (f.config.value_form != TeachingValueForm::kSeparate)
    out << "value-form " << TeachingValueFormName(f.config.value_form) << "\n";
  if (!f.config.budget_feature) out << "budget-feature no\n";
  if (f.config.budget_tiles > 0) out << "budget-tiles " << f.config.budget_tiles << "\n";
  if (f.config.intention_one_hot) out << "intention-feature one-hot\n";
  if (f.config.tiled())
    out << "tilings " << f.config.tilings << "\n"
        << "episode-bins " << f.config.episode_bins << "\n"
        << "advice-bins " << f.config.advice_bins << "\n"
        << "tiling-seed " << f.config.tiling_seed << "\n"
        << "acting-sparse " << (f.config.acting_sparse ? "yes" : "no") << "\n";
  if (f.config.params.epsilon != 0) out << "epsilon " << num(f.config.params.epsilon) << "\n";
  if (f.config.keep_best) out << "keep-best yes\n";
  out << "sessions " << f.sessions << "\n"
      << "session-episodes " << num(f.mean_session_episodes) << "\n"
      << "budget-finish " << num(f.mean_budget_finish) << "\n"
      << "seed " << f.seed << "\n";
  if (!f.command.empty()) out << "command " << f.command << "\n";
  if (!f.validation_scores.empty()) {
    out << "validation";
    for (const double v : f.validation_scores) out << " " << num(v);
    out << "\nchosen " << f.chosen << "\n";
  }
  out << "bias " << num(f.bias) << "\n"
      << "weights " << f.weights.size() << "\n";
  for (double w : f.weights) out << num(w) << "\n";
  out << "end\n";
  return out.str();
}

void WriteTeacherFile(const std::string& path, const TeacherFile& file) {
  WriteTextFileAtomically(path, FormatTeacherFile(file), "teacher file");
}

}  // namespace ltt
