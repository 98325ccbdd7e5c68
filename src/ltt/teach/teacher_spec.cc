#include "ltt/teach/teacher_spec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/teach/early_advising.h"
#include "ltt/teach/every_n_steps.h"
#include "ltt/teach/importance_advising.h"
#include "ltt/teach/predictive_advising.h"

namespace ltt {
namespace {

const std::map<std::string, std::set<std::string>>& KnownParams() {
  static const std::map<std::string, std::set<std::string>> known = {
      {"none", {}},
      {"early", {}},
      {"every", {"n"}},
      {"importance", {"t", "spacing", "decay", "decay_gamma"}},
      {"mistake", {"t", "spacing", "decay", "decay_gamma"}},
      {"predictive", {"t", "c"}},
      {"qteach-off", {"policy"}},
      {"qteach-on", {"policy"}},
      {"zimmer", {"policy"}},
  };
  return known;
}

std::string Join(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

double Number(const TeacherSpec& spec, const std::string& key, double fallback, double lo,
              double hi) {
  const auto it = spec.params.find(key);
  if (it == spec.params.end()) return fallback;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < lo ||
      v > hi) {
    std::ostringstream range;
    range << lo << ".." << hi;
    throw Error("teacher '" + spec.text + "': " + key + "=" + it->second +
                ": expected a number in " + range.str());
  }
  return v;
}

ThresholdOptions Thresholds(const TeacherSpec& spec, double default_t) {
  ThresholdOptions o;
  o.threshold = Number(spec, "t", default_t, 0, 1e12);
  o.spacing = static_cast<int>(Number(spec, "spacing", 0, 0, 1e9));
  o.decay_factor = Number(spec, "decay", 0, 0, 1e9);
  o.decay_gamma = Number(spec, "decay_gamma", 0.9, 0, 1);
  return o;
}

}  // namespace

std::string TeacherSpec::Get(const std::string& key, const std::string& fallback) const {
  const auto it = params.find(key);
  return it == params.end() ? fallback : it->second;
}

TeacherSpec ParseTeacherSpec(const std::string& text) {
  TeacherSpec spec;
  spec.text = text;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  const auto known = KnownParams().find(spec.name);
  if (known == KnownParams().end()) {
    std::set<std::string> names;
    for (const auto& [n, _] : KnownParams()) names.insert(n);
    throw Error("teacher '" + text + "': unknown teacher '" + spec.name + "' (expected one of " +
                Join(names) + ")");
  }
  if (colon != std::string::npos) {
    std::istringstream in(text.substr(colon + 1));
    for (std::string kv; std::getline(in, kv, ',');) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw Error("teacher '" + text + "': '" + kv + "': expected key=value");
      const std::string key = kv.substr(0, eq);
      if (!known->second.count(key))
        throw Error("teacher '" + text + "': unknown parameter '" + key + "' (expected " +
                    Join(known->second) + ")");
      if (spec.params.count(key))
        throw Error("teacher '" + text + "': parameter '" + key + "' given twice");
      spec.params[key] = kv.substr(eq + 1);
    }
  }
  return spec;
}

std::unique_ptr<Teacher> MakeTeacher(const TeacherSpec& spec, const TeacherFile* learned) {
  if (spec.name == "none") return std::make_unique<NoAdvice>();
  if (spec.name == "early") return std::make_unique<EarlyAdvising>();
  if (spec.name == "every")
    return std::make_unique<EveryNSteps>(static_cast<int>(Number(spec, "n", 4, 1, 1e9)));
  if (spec.name == "importance") return std::make_unique<ImportanceAdvising>(Thresholds(spec, 200));
  if (spec.name == "mistake") return std::make_unique<MistakeCorrecting>(Thresholds(spec, 100));
  if (spec.name == "predictive")
    return std::make_unique<PredictiveAdvising>(Number(spec, "t", 200, 0, 1e12),
                                                Number(spec, "c", 1000, 1e-9, 1e12));
  // learned teachers: from the given file, or the spec's policy=FILE
  TeacherFile from_disk;
  if (!learned) {
    const std::string path = spec.Get("policy", "");
    if (path.empty())
      throw Error("teacher '" + spec.text +
                  "': a learned teacher needs policy=FILE (made by ltt train-teacher)");
    from_disk = ReadTeacherFile(path);
    learned = &from_disk;
  }
  if (TeacherKindName(learned->config.kind) != spec.name)
    throw Error("teacher '" + spec.text + "': the teacher file holds a " +
                TeacherKindName(learned->config.kind) + " teacher");
  return std::make_unique<LearnedTeacher>(learned->MakeTeacher());
}

}  // namespace ltt
