#include "ltt/learn/policy_file.h"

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

constexpr long kMaxSparseWeights = 10'000'000;

// Domain and view names: lower-case letters, digits and '-', as the registry spells them.
bool IsName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char ch : s)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_'))
      return false;
  return true;
}

double ParseNumber(const std::string& source, int line, const std::string& what,
                   const std::string& text) {
  return ParseFiniteNumber(source, line, what, text);
}

std::string FeatureSetForCount(std::size_t n) {
  if (n == 7) return "custom";
  if (n == 16) return "depth";
  return "";
}

void CheckFeatures(const std::string& source, int line, const Policy& p,
                   const std::optional<std::string>& expected) {
  if (expected && p.features != *expected)
    Fail(source, line,
         "policy is for feature set '" + p.features + "', expected '" + *expected + "'");
}

Policy ParsePlain(const std::vector<std::string>& lines, const std::string& source,
                  const std::optional<std::string>& expected) {
  Policy p;
  p.plain_format = true;
  std::vector<double> values;
  int last_line = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = Trim(lines[i]);
    if (t.empty()) continue;
    last_line = static_cast<int>(i) + 1;
    char* end = nullptr;
    if (values.empty() && (std::strtod(t.c_str(), &end), end == t.c_str()))  // not even a number
      Fail(source, last_line,
           "not a policy file (expected 'ltt-policy 1', or the plain format: the bias, then one "
           "weight per line)");
    values.push_back(ParseWeight(source, last_line, "weight", t));
  }
  if (values.empty()) Fail(source, 1, "empty policy file");
  p.bias = values.front();
  p.weights.assign(values.begin() + 1, values.end());
  p.features = FeatureSetForCount(p.weights.size());
  if (p.features.empty())
    Fail(source, last_line,
         std::to_string(p.weights.size()) +
             " weights after the bias: expected 7 (custom) or 16 (depth)");
  CheckFeatures(source, last_line, p, expected);
  return p;
}

}  // namespace

void Policy::ApplyTo(Learner& learner) const {
  if (static_cast<int>(weights.size()) != learner.q().size())
    throw Error("policy has " + std::to_string(weights.size()) + " weights, the learner " +
                std::to_string(learner.q().size()));
  learner.q().SetWeights(bias, weights);
  learner.set_rho(rho);
}

Policy Policy::FromLearner(const Learner& learner, const std::string& features) {
  Policy p;
  p.features = features;
  p.algorithm = std::string(learner.algorithm());
  p.params = learner.params();
  p.rho = learner.rho();
  p.bias = learner.q().bias();
  const auto weights = learner.q().weights();
  p.weights.assign(weights.begin(), weights.end());
  return p;
}

Policy ParsePolicy(const std::string& text, const std::string& source,
                   const std::optional<std::string>& expected) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  std::size_t first = 0;
  while (first < lines.size() && Trim(lines[first]).empty()) ++first;
  if (first == lines.size()) Fail(source, 1, "empty policy file");
  if (Trim(lines[first]).rfind("ltt-policy", 0) != 0) return ParsePlain(lines, source, expected);

  Policy p;
  const int header_line = static_cast<int>(first) + 1;
  {
    std::istringstream h(Trim(lines[first]));
    std::string magic, version;
    h >> magic >> version;
    if (magic != "ltt-policy" || version != "1")
      Fail(source, header_line,
           "'" + Trim(lines[first]) + "': expected 'ltt-policy 1' (a newer ltt wrote this file?)");
  }
  bool have_features = false, have_bias = false, have_eval_mean = false, ended = false;
  long weight_count = -1;
  std::map<std::string, int> seen;  // key -> the line it was first given on
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::string t = Trim(lines[i]);
    if (t.empty() || t[0] == '#') continue;
    if (ended) Fail(source, line, "text after 'end'");
    const auto space = t.find_first_of(" \t");
    const std::string key = t.substr(0, space);
    const std::string value = space == std::string::npos ? "" : Trim(t.substr(space));
    if (const auto [it, fresh] = seen.emplace(key, line); !fresh)
      Fail(source, line,
           "'" + Shorten(key) + "' given twice (first on line " + std::to_string(it->second) +
               "): expected each key once");
    if (key == "domain") {
      if (!IsName(value))
        Fail(source, line, "domain '" + Shorten(value) + "': expected a domain name");
      if (have_features) Fail(source, line, "the domain line comes before the features line");
      p.domain = value;
    } else if (key == "features") {
      if (p.domain == "pacman" && value != "depth" && value != "custom")
        Fail(source, line, "features '" + Shorten(value) + "': expected depth or custom");
      if (!IsName(value))
        Fail(source, line, "features '" + Shorten(value) + "': expected a feature view name");
      p.features = value;
      have_features = true;
    } else if (key == "algorithm") {
      // sarsa, q, r, unknown (a plain reference file), or a learner registered since
      if (!IsName(value))
        Fail(source, line, "algorithm '" + Shorten(value) + "': expected sarsa, q, r or unknown");
      p.algorithm = value;
    } else if (key == "alpha") {
      p.params.alpha = ParseNumber(source, line, "alpha", value);
    } else if (key == "epsilon") {
      p.params.epsilon = ParseNumber(source, line, "epsilon", value);
    } else if (key == "gamma") {
      p.params.gamma = ParseNumber(source, line, "gamma", value);
    } else if (key == "lambda") {
      p.params.lambda = ParseNumber(source, line, "lambda", value);
    } else if (key == "beta") {
      p.params.beta = ParseNumber(source, line, "beta", value);
    } else if (key == "rho") {
      p.rho = ParseWeight(source, line, "rho", value);
    } else if (key == "episodes") {
      const double v = ParseNumber(source, line, "episodes", value);
      if (v < 0 || v > 1e15 || v != std::floor(v))
        Fail(source, line, "episodes '" + value + "': expected a whole number in 0..10^15");
      p.episodes = static_cast<long>(v);
    } else if (key == "seed") {
      char* end = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
      if (!IsStrictInteger(value, false) || *end != '\0' || errno == ERANGE)
        Fail(source, line, "seed '" + Shorten(value) + "': expected a whole number in 0..2^64-1");
      p.seed = v;
    } else if (key == "command") {
      p.command = value;
    } else if (key == "eval_games") {
      const double v = ParseNumber(source, line, "eval_games", value);
      if (v < 1 || v > 1e15 || v != std::floor(v))
        Fail(source, line, "eval_games '" + value + "': expected a whole number in 1..10^15");
      p.eval_games = static_cast<long>(v);
    } else if (key == "eval_mean") {
      p.eval_mean = ParseNumber(source, line, "eval_mean", value);
      have_eval_mean = true;
    } else if (key == "bias") {
      p.bias = ParseWeight(source, line, "bias", value);
      have_bias = true;
    } else if (key == "weights") {
      const double v = ParseNumber(source, line, "weights", value);
      // Pac-Man's views are dense and small; a tile coding or a table may have millions
      const long most = p.domain == "pacman" ? kMaxFeatures : kMaxSparseWeights;
      if (v < 0 || v > static_cast<double>(most) || v != std::floor(v))
        Fail(source, line,
             "weights '" + value + "': expected a count in 0.." + std::to_string(most));
      weight_count = static_cast<long>(v);
      for (long k = 0; k < weight_count; ++k) {
        ++i;
        if (i >= lines.size())
          Fail(source, static_cast<int>(i),
               "file ends after " + std::to_string(k) + " of " + std::to_string(weight_count) +
                   " weights (truncated?)");
        p.weights.push_back(ParseWeight(source, static_cast<int>(i) + 1,
                                        "weight " + std::to_string(k + 1), Trim(lines[i])));
      }
    } else if (key == "end") {
      ended = true;
    } else {
      Fail(source, line,
           "unknown key '" + key +
               "' (expected domain, features, algorithm, alpha, epsilon, gamma, lambda, beta, rho, "
               "episodes, seed, command, eval_games, eval_mean, bias, weights or end)");
    }
  }
  const int last = static_cast<int>(lines.size());
  if (!have_features) Fail(source, last, "no 'features' line");
  if (!have_bias) Fail(source, last, "no 'bias' line");
  if (weight_count < 0) Fail(source, last, "no 'weights' line");
  if (!ended) Fail(source, last, "no 'end' line (truncated file?)");
  if ((p.eval_games > 0) != have_eval_mean)
    Fail(source, last, "eval_games and eval_mean come together: one of them is missing");
  // other domains' sizes are checked against the domain when the policy is used
  const int needed =
      p.domain == "pacman" ? FeatureSetSize(p.features) : static_cast<int>(p.weights.size());
  if (static_cast<int>(p.weights.size()) != needed)
    Fail(source, last,
         std::to_string(p.weights.size()) + " weights for feature set '" + p.features +
             "', expected " + std::to_string(needed));
  try {
    p.params.Validate();
  } catch (const Error& e) {
    Fail(source, last, e.what());
  }
  CheckFeatures(source, header_line, p, expected);
  return p;
}

Policy ReadPolicy(const std::string& path, const std::optional<std::string>& expected) {
  return ParsePolicy(ReadTextFile(path, "policy file"), path, expected);
}

std::string FormatPolicy(const Policy& p) {
  const auto number = ExactNumber;
  std::ostringstream out;
  out << "ltt-policy 1\n"
      << (p.domain != "pacman" ? "domain " + p.domain + "\n" : "") << "features " << p.features
      << "\n"
      << "algorithm " << p.algorithm << "\n"
      << "alpha " << number(p.params.alpha) << "\n"
      << "epsilon " << number(p.params.epsilon) << "\n"
      << "gamma " << number(p.params.gamma) << "\n"
      << "lambda " << number(p.params.lambda) << "\n"
      << "beta " << number(p.params.beta) << "\n"
      << "rho " << number(p.rho) << "\n"
      << "episodes " << p.episodes << "\n"
      << "seed " << p.seed << "\n";
  if (!p.command.empty()) out << "command " << p.command << "\n";
  if (p.eval_games > 0)
    out << "eval_games " << p.eval_games << "\n"
        << "eval_mean " << number(p.eval_mean) << "\n";
  out << "bias " << number(p.bias) << "\n"
      << "weights " << p.weights.size() << "\n";
  for (double w : p.weights) out << number(w) << "\n";
  out << "end\n";
  return out.str();
}

void WritePolicy(const std::string& path, const Policy& policy) {
  WriteTextFileAtomically(path, FormatPolicy(policy), "policy file");
}

}  // namespace ltt
