#include "ltt/registry/student_spec.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/pacman/pacman_domain.h"
#include "ltt/registry/registry.h"

namespace ltt {

StudentSpec StudentSpec::Parse(const std::string& text, const Domain* domain) {
  static const PacmanDomain pacman;
  if (!domain) domain = &pacman;
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  auto fail = [&](const std::string& what) -> void {
    throw Error("student '" + text + "': " + what);
  };
  if (parts.size() < 2) fail("expected ALGORITHM:FEATURES, e.g. sarsa:" + domain->default_view());
  StudentSpec s;
  s.text = text;
  s.algorithm = parts[0];
  const std::vector<std::string> algorithms = LearnerNames();
  if (std::find(algorithms.begin(), algorithms.end(), s.algorithm) == algorithms.end())
    fail("algorithm '" + Shorten(s.algorithm) + "': expected " + NameList(algorithms));
  s.features = parts[1];
  if (!domain->FindView(s.features)) {
    std::vector<std::string> views;
    for (const ViewInfo& v : domain->views()) views.push_back(v.name);
    fail("features '" + Shorten(s.features) + "': expected " + NameList(views) + " (the views of " +
         domain->name() + ")");
  }
  s.params = domain->StudentParams(s.algorithm);
  s.form = domain->StudentValueForm(s.features);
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
