#include "ltt/registry/student_spec.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/number.h"
#include "ltt/learn/learner_param_schema.h"
#include "ltt/registry/registry.h"

namespace ltt {

StudentSpec StudentSpec::Parse(const std::string& text, const Domain& domain) {
  // every part between colons, the empty ones too: "sarsa:custom:" has nothing after its ':'
  std::vector<std::string> parts(1);
  for (const char c : text) {
    if (c == ':')
      parts.emplace_back();
    else
      parts.back().push_back(c);
  }
  auto fail = [&](const std::string& what) -> void {
    throw Error("student '" + text + "': " + what);
  };
  if (parts.size() < 2) fail("expected ALGORITHM:FEATURES, e.g. sarsa:" + domain.default_view());
  StudentSpec s;
  s.text = text;
  s.algorithm = parts[0];
  const std::vector<std::string> algorithms = LearnerNames();
  if (std::find(algorithms.begin(), algorithms.end(), s.algorithm) == algorithms.end())
    fail("algorithm '" + Shorten(s.algorithm) + "': expected " + NameList(algorithms));
  s.features = parts[1];
  if (!domain.FindView(s.features)) {
    std::vector<std::string> views;
    for (const ViewInfo& v : domain.views()) views.push_back(v.name);
    fail("features '" + Shorten(s.features) + "': expected " + NameList(views) + " (the views of " +
         domain.name() + ")");
  }
  s.params = domain.StudentParams(s.algorithm);
  s.form = domain.StudentValueForm(s.features);
  for (std::size_t i = 2; i < parts.size(); ++i) {
    if (parts[i].empty()) fail("nothing after ':': expected key=value[,key=value...]");
    std::vector<std::string> kvs(1);
    for (const char c : parts[i]) {
      if (c == ',')
        kvs.emplace_back();
      else
        kvs.back().push_back(c);
    }
    for (const std::string& kv : kvs) {
      if (kv.empty()) fail("an empty parameter (a stray ','): expected key=value[,key=value...]");
      const auto eq = kv.find('=');
      if (eq == std::string::npos) fail("'" + Shorten(kv) + "': expected key=value");
      const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
      const std::optional<double> parsed = ParseStrictNumber(value);
      if (!parsed)
        fail(Shorten(key) + "=" + Shorten(value) + ": expected " + StrictNumberExpected());
      const LearnerParamField* field = FindLearnerParamField(key);
      if (!field) fail("unknown parameter '" + key + "' (expected " + LearnerParamKeyList() + ")");
      s.params.*field->member = *parsed;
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
