#include "ltt/pacman/student_spec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "ltt/core/error.h"

namespace ltt {

StudentSpec StudentSpec::Parse(const std::string& text) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  auto fail = [&](const std::string& what) -> void {
    throw Error("student '" + text + "': " + what);
  };
  if (parts.size() < 2) fail("expected ALGORITHM:FEATURES, e.g. sarsa:depth or sarsa:custom");
  StudentSpec s;
  s.text = text;
  s.algorithm = parts[0];
  if (s.algorithm != "sarsa" && s.algorithm != "q" && s.algorithm != "r")
    fail("algorithm '" + s.algorithm + "': expected sarsa, q or r");
  s.features = parts[1];
  if (s.features != "depth" && s.features != "custom")
    fail("features '" + s.features + "': expected depth or custom");
  s.params = LearnerParams::Defaults(s.algorithm);
  for (std::size_t i = 2; i < parts.size(); ++i) {
    std::istringstream kvs(parts[i]);
    for (std::string kv; std::getline(kvs, kv, ',');) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) fail("'" + kv + "': expected key=value");
      const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        fail(key + "=" + value + ": expected a number");
      if (key == "alpha")
        s.params.alpha = v;
      else if (key == "epsilon")
        s.params.epsilon = v;
      else if (key == "gamma")
        s.params.gamma = v;
      else if (key == "lambda")
        s.params.lambda = v;
      else if (key == "beta")
        s.params.beta = v;
      else
        fail("unknown parameter '" + key + "' (expected alpha, epsilon, gamma, lambda or beta)");
    }
  }
  try {
    s.params.Validate();
  } catch (const Error& e) {
    fail(e.what());
  }
  return s;
}

}  // namespace ltt
