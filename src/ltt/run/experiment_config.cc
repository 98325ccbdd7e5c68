#include "ltt/run/experiment_config.h"

#include <sys/stat.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/fnv1a.h"
#include "ltt/core/text_file.h"
#include "ltt/core/toml_keys.h"
#include "ltt/learn/learner_param_schema.h"
#include "ltt/learn/policy_file.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/student_spec.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/arm_matrix.h"
#include "ltt/run/trial.h"
#include "ltt/teach/learned_teacher.h"

namespace ltt {
namespace {

std::set<std::string> AsSet(const std::vector<std::string>& names) {
  return {names.begin(), names.end()};
}

std::vector<std::string> ViewNames(const Domain& domain) {
  std::vector<std::string> names;
  for (const ViewInfo& v : domain.views()) names.push_back(v.name);
  return names;
}

std::vector<std::string> LearnedTeacherNames() {
  std::vector<std::string> names;
  for (const TeacherEntry& t : TeacherEntries())
    if (t.learned) names.push_back(t.name);
  return names;
}

// An acting block's defaults are the domain's: its default view and, once the learner is
// known, the domain's acting settings for that learner (on Pac-Man the paper's, see
// docs/experiments.md).
void DomainDefaults(const Domain& domain, ActingBlock& a) { a.features = domain.default_view(); }

void DomainLearnerDefaults(const Domain& domain, ActingBlock& a) {
  a.params = domain.ActingParams(a.learner);
}

// The parameter `key` of the domain named at the start of `spec`, or null: experiment files
// give some domain parameters (Pac-Man's rules) as keys of their own.
const ParamSpec* DomainParam(const std::string& spec, const std::string& key) {
  const DomainEntry& entry = FindDomainEntry(spec.substr(0, spec.find(':')), "domain");
  for (const ParamSpec& p : entry.params)
    if (p.key == key) return &p;
  return nullptr;
}

// Reads one table's keys into a struct, checking names, types and ranges.
class Reader {
 public:
  // `source`: where an [[arm]] table came from, when a [[matrix]] made it (its values have
  // no source positions of their own)
  Reader(const std::string& file, const toml::table& table, std::string prefix,
         const ArmSource* source = nullptr)
      : file_(file), table_(table), prefix_(std::move(prefix)), source_(source) {}

  [[noreturn]] void Fail(const toml::node* node, const std::string& key,
                         const std::string& what) const {
    std::string where = file_;
    const int expanded = source_ ? source_->LineOf(node) : 0;
    if (node && node->source().begin.line > 0)
      where += ":" + std::to_string(node->source().begin.line);
    else if (expanded > 0)
      where += ":" + std::to_string(expanded);
    else if (!node && table_.source().begin.line > 0)
      where += ":" + std::to_string(table_.source().begin.line);
    else if (!node && source_ && source_->line > 0)
      where += ":" + std::to_string(source_->line);
    else
      where += ":(override)";
    // an expanded arm's error names the arm: the block's line alone does not say which one
    const std::string arm = source_ && !source_->arm.empty()
                                ? " (" + source_->noun + " '" + Shorten(source_->arm) + "')"
                                : "";
    throw Error(where + ": " + prefix_ + key + ": " + what + arm);
  }

  void String(const char* key, std::string& out, const std::set<std::string>& allowed = {}) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (!n) return;
    const auto v = n->value<std::string>();
    if (!n->is_string() || !v) Fail(n, key, "expected a string");
    if (!allowed.empty() && !allowed.count(*v)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(n, key, "'" + Shorten(*v) + "': expected one of " + list);
    }
    out = *v;
  }
  // A name of the experiment, an arm, an acting policy or a teacher: it becomes part of store
  // keys, job names and report paths, so it may hold '/' separators ("low/early") but may not
  // be empty, start with '/', have an empty part ("a//b", "a/"), a part "." or "..", or hold
  // control characters.
  void Name(const char* key, std::string& out) {
    String(key, out);
    const toml::node* n = table_.get(key);
    if (!n) return;
    const std::string quoted = "'" + Shorten(out) + "': ";
    if (out.empty()) Fail(n, key, quoted + "a name may not be empty");
    for (const char c : out)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        Fail(n, key, "a name may not hold control characters");
    if (out.front() == '/') Fail(n, key, quoted + "a name may not start with '/'");
    std::size_t start = 0;
    while (true) {
      const std::size_t end = std::min(out.find('/', start), out.size());
      const std::string part = out.substr(start, end - start);
      if (part.empty()) Fail(n, key, quoted + "a name may not have an empty part");
      if (part == "." || part == "..")
        Fail(n, key, quoted + "a name may not have a part '" + part + "'");
      if (end == out.size()) break;
      start = end + 1;
    }
  }
  void Int(const char* key, int& out, long lo, long hi) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (!n) return;
    if (!n->is_integer()) Fail(n, key, "expected a whole number");
    const auto v = *n->value<std::int64_t>();
    if (v < lo || v > hi)
      Fail(n, key,
           std::to_string(v) + ": expected " + std::to_string(lo) + ".." + std::to_string(hi));
    out = static_cast<int>(v);
  }
  void Seed(const char* key, std::uint64_t& out) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (!n) return;
    if (!n->is_integer() || *n->value<std::int64_t>() < 0)
      Fail(n, key, "expected a whole number >= 0");
    out = static_cast<std::uint64_t>(*n->value<std::int64_t>());
  }
  void Double(const char* key, double& out, double lo, double hi) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (!n) return;
    if (!n->is_number()) Fail(n, key, "expected a number");
    const double v = *n->value<double>();
    if (!(v >= lo && v <= hi)) {
      std::ostringstream m;
      m << v << ": expected a number in " << lo << ".." << hi;
      Fail(n, key, m.str());
    }
    out = v;
  }
  // a number in lo..hi, or the string "auto" (then `automatic`)
  void DoubleOrAuto(const char* key, double& out, double lo, double hi, double automatic) {
    const toml::node* n = table_.get(key);
    if (n && n->is_string()) {
      seen_.insert(key);
      if (*n->value<std::string>() != "auto")
        Fail(n, key, "'" + Shorten(*n->value<std::string>()) + "': expected a number or \"auto\"");
      out = automatic;
      return;
    }
    Double(key, out, lo, hi);
  }
  void Bool(const char* key, bool& out) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (!n) return;
    if (!n->is_boolean()) Fail(n, key, "expected true or false");
    out = *n->value<bool>();
  }
  void Required(const char* key) const {
    if (!table_.get(key)) Fail(nullptr, key, "missing (required)");
  }
  // Anything not read is a typo or a key of a newer version: refuse it.
  void NoOthers() const {
    for (auto&& [k, v] : table_) {
      const std::string key(k.str());
      if (!seen_.count(key)) {
        std::string list;
        for (const auto& s : seen_) list += (list.empty() ? "" : ", ") + s;
        Fail(&v, key, "unknown key (expected one of " + list + ")");
      }
    }
  }

 private:
  std::string file_;
  const toml::table& table_;
  std::string prefix_;
  const ArmSource* source_;
  std::set<std::string> seen_;
};

// The experiment file's text: a regular file of at most 16 MiB, so a wrong path (a device, a
// FIFO, a disk image) gets an error that says so rather than "no such file" or a hang.
std::string ReadExperimentText(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": no such experiment file");
  if (S_ISDIR(st.st_mode)) throw Error(path + ": not an experiment file: it is a directory");
  if (!S_ISREG(st.st_mode))
    throw Error(path + ": not an experiment file: not a regular file (a device, FIFO or socket)");
  return ReadTextFile(path, "experiment file");
}

toml::table ParseFile(const std::string& path) {
  const std::string text = ReadExperimentText(path);
  CheckTomlKeyDepth(text, path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw Error(path + ":" + std::to_string(e.source().begin.line) + ": " +
                std::string(e.description()));
  }
}

// Sets dotted.key = value in the tree; a key naming an array of tables applies to each.
void Assign(toml::table& root, const std::string& dotted, const toml::node& value,
            const std::string& origin) {
  // section.key or section.NAME.key; names may hold dots ("q-gamma-0.9"), sections and keys not
  const auto first = dotted.find('.'), last = dotted.rfind('.');
  const std::string quoted = "'" + Shorten(dotted) + "'";
  if (first == std::string::npos)
    throw Error(origin + ": " + quoted + ": expected section.key (e.g. experiment.trials)");
  const std::string section_name = dotted.substr(0, first), key = dotted.substr(last + 1);
  const bool named = first != last;
  const std::string name = named ? dotted.substr(first + 1, last - first - 1) : "";
  // scales are chosen whole (--scale NAME), before the overrides: one cannot be edited
  if (section_name == "scale")
    throw Error(origin + ": " + quoted +
                ": scales cannot be overridden (choose one with --scale NAME and override the "
                "keys themselves, e.g. experiment.trials=3)");
  // blocks are expanded before the scale and the overrides, which see only the arms made
  if (section_name == "matrix")
    throw Error(origin + ": " + quoted +
                ": a [[matrix]] is expanded into its arms before scales and overrides apply: "
                "set the arms' keys instead (arm.KEY, or arm.NAME.KEY for one arm)");
  if (section_name == "teacher_matrix")
    throw Error(origin + ": " + quoted +
                ": a [[teacher_matrix]] is expanded into its teachers before scales and "
                "overrides apply: set the teachers' keys instead (teacher.KEY, or "
                "teacher.NAME.KEY for one teacher)");
  toml::node* section = root.get(section_name);
  // [experiment] and [protocol] are optional tables: their keys can be set even when absent
  if (!section && !named && (section_name == "experiment" || section_name == "protocol"))
    section = root.insert(section_name, toml::table{}).first->second.as_table();
  if (!section)
    throw Error(origin + ": " + quoted + ": no section '" + Shorten(section_name) +
                "' in the experiment");
  std::vector<toml::table*> targets;
  if (auto* t = section->as_table()) targets.push_back(t);
  if (auto* a = section->as_array())
    for (auto& e : *a)
      if (auto* t = e.as_table()) targets.push_back(t);
  if (named) {  // arm.NAME.key: one element of an array of tables by name
    std::vector<toml::table*> matching;
    for (auto* t : targets)
      if (auto n = (*t)["name"].value<std::string>(); n && *n == name) matching.push_back(t);
    if (matching.empty())
      throw Error(origin + ": " + quoted + ": no " + section_name + " named '" + Shorten(name) +
                  "'");
    targets = matching;
  }
  // no key takes an array or a table: refuse them rather than silently keep the old value
  if (!value.is_value())
    throw Error(origin + ": " + quoted + ": expected a number, true/false or a string");
  for (auto* t : targets) {
    value.visit([&](auto&& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (toml::is_value<T>) t->insert_or_assign(key, v);
    });
  }
}

toml::table OverrideValue(const std::string& text, const std::string& origin) {
  CheckTomlKeyDepth(text, origin);  // "1\na.a.a... = 2" would reach toml++ too
  try {
    return toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    // a bare word: take it as a string
    toml::table t;
    t.insert("v", text);
    return t;
  }
}

}  // namespace

std::string HexDigest(const std::string& text) {
  const std::uint64_t h = Fnv1a64LegacyBasis(text);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::shared_ptr<const Domain> ExperimentConfig::MakeDomain() const {
  if (!DomainParam(domain, "rules")) return ltt::MakeDomain(domain);
  return ltt::MakeDomain(domain + (domain.find(':') == std::string::npos ? ":" : ",") +
                         "rules=" + rules);
}

const ActingBlock* ExperimentConfig::FindActing(const std::string& n) const {
  for (const auto& a : acting)
    if (a.name == n) return &a;
  return nullptr;
}

const TeacherBlock* ExperimentConfig::FindTeacher(const std::string& n) const {
  for (const auto& t : teachers)
    if (t.name == n) return &t;
  return nullptr;
}

namespace {

// The keys of an [[arm]] table; a [[matrix]] block sets any of them.
const std::vector<std::string>& ArmKeys() {
  static const std::vector<std::string> keys = {
      "name",   "panel",     "student",          "teacher", "learned",
      "acting", "intention", "acting_per_trial", "budget",  "update_acting"};
  return keys;
}

// The keys of a [[teacher]] table; a [[teacher_matrix]] block sets any of them.
const std::vector<std::string>& TeacherKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"name",     "kind",    "intention", "student", "acting",
                                  "sessions", "horizon", "span",      "budget"};
    // the teacher's own learner parameters, by the schema's keys (epsilon is epsilon_start)
    for (double LearnerParams::*member : {&LearnerParams::epsilon, &LearnerParams::alpha,
                                          &LearnerParams::gamma, &LearnerParams::lambda})
      k.emplace_back(LearnerParamFieldOf(member).key);
    for (const char* key : {"gap_feature", "acting_state", "budget_feature", "value_form",
                            "budget_tiles", "tilings", "episode_bins", "advice_bins", "keep_best",
                            "intention_feature", "candidates", "validation_trials"})
      k.emplace_back(key);
    return k;
  }();
  return keys;
}

// The most arms one [[matrix]] may make: its combinations are held in memory while it
// expands, and the job limit (kMaxJobs) is checked only once the trials are known; at 30
// trials an experiment has room for some 33,000 arms.
constexpr long kMaxMatrixArms = 100000;

// Loading, stage by stage: each stage reads the tree the one before left.
class Loader {
 public:
  Loader(const std::string& path, const std::string& scale) : path_(path) { c_.scale = scale; }

  ExperimentConfig Load(const std::vector<std::string>& overrides) {
    root_ = ParseFile(path_);
    sources_ = ExpandArmMatrices(root_, path_, ArmKeys(), kMaxMatrixArms);
    teacher_sources_ =
        ExpandMatrices(root_, path_, TeacherMatrixKind(), TeacherKeys(), kMaxMatrixArms);
    ApplyScale();
    ApplyOverrides(overrides);
    CheckSections();
    ReadExperiment();
    ReadProtocol();
    Each("acting", [&](const toml::table& t, const std::string& prefix, std::size_t) {
      ReadActing(t, prefix);
    });
    Each("teacher", [&](const toml::table& t, const std::string& prefix, std::size_t i) {
      const ArmSource* source = i < teacher_sources_.size() ? &teacher_sources_[i] : nullptr;
      ReadTeacher(t, source ? source->prefix : prefix, source);
    });
    Each("arm", [&](const toml::table& t, const std::string& prefix, std::size_t i) {
      // an expanded tree: hand-written arms keep their own index, expanded ones their block's
      const ArmSource* source = i < sources_.size() ? &sources_[i] : nullptr;
      ReadArm(t, source ? source->prefix : prefix, source);
    });
    CheckSize();
    Resolve();
    return std::move(c_);
  }

 private:
  // 1. the scale's overrides
  void ApplyScale() {
    if (c_.scale.empty()) return;
    const toml::table* scales = root_["scale"].as_table();
    const toml::table* chosen = scales ? (*scales)[c_.scale].as_table() : nullptr;
    if (!chosen) {
      std::string names;
      if (scales)
        for (auto&& [k, _] : *scales) names += (names.empty() ? "" : ", ") + std::string(k.str());
      throw Error(path_ + ": scale '" + c_.scale +
                  "' is not defined (defined: " + (names.empty() ? "none" : names) + ")");
    }
    // a table's keys come sorted, not in file order: apply section.key before section.NAME.key
    // so the more specific one wins wherever it is written
    for (const bool named : {false, true})
      for (auto&& [k, v] : *chosen) {
        const std::string dotted(k.str());
        if ((dotted.find('.') != dotted.rfind('.')) == named)
          Assign(root_, dotted, v, path_ + ":" + std::to_string(v.source().begin.line));
      }
  }

  // 2. the command line's overrides, after the scale's
  void ApplyOverrides(const std::vector<std::string>& overrides) {
    for (const std::string& o : overrides) {
      const auto eq = o.find('=');
      if (eq == std::string::npos || eq == 0)
        throw Error("override '" + Shorten(o) + "': expected key=value");
      const std::string origin = "override '" + Shorten(o) + "'";
      const toml::table value = OverrideValue(o.substr(eq + 1), origin);
      Assign(root_, o.substr(0, eq), *value.get("v"), origin);
    }
    root_.erase("scale");
  }

  void CheckSections() const {
    for (auto&& [k, v] : root_) {
      const std::string key(k.str());
      if (key != "experiment" && key != "protocol" && key != "acting" && key != "teacher" &&
          key != "arm")
        Reader(path_, root_, "")
            .Fail(&v, key,
                  "unknown section (expected experiment, protocol, acting, teacher, arm, matrix, "
                  "teacher_matrix, scale)");
    }
  }

  void ReadExperiment() {
    const toml::table* exp = root_["experiment"].as_table();
    if (!exp) throw Error(path_ + ": [experiment]: missing (required)");
    Reader r(path_, *exp, "experiment.");
    r.Required("name");
    r.Name("name", c_.name);
    r.Seed("seed", c_.seed);
    r.Int("trials", c_.trials, 1, 100000);
    r.String("domain", c_.domain);
    try {
      domain_ = MakeDomain(c_.domain);
    } catch (const Error& e) {
      r.Fail(exp->get("domain"), "domain", e.what());
    }
    // rules is a parameter of the domain (Pac-Man's) given as a key of its own
    if (const ParamSpec* rules = DomainParam(c_.domain, "rules"))
      r.String("rules", c_.rules, {rules->choices.begin(), rules->choices.end()});
    else if (exp->contains("rules"))
      r.Fail(exp->get("rules"), "rules",
             "game rules are Pac-Man's; domain '" + c_.domain + "' has none");
    r.NoOthers();
  }

  void ReadProtocol() {
    const toml::table* p = root_["protocol"].as_table();
    if (!p) return;
    Reader r(path_, *p, "protocol.");
    r.Int("episodes", c_.episodes, 1, 100000000);
    r.Int("eval_every", c_.eval_every, 0, 100000000);
    r.Int("eval_games", c_.eval_games, 1, 100000);
    r.NoOthers();
  }

  // fn(table, "section[i].", i) for every table of [[section]]
  template <typename Fn>
  void Each(const char* section, Fn&& fn) const {
    const toml::node* n = root_.get(section);
    if (!n) return;
    const toml::array* arr = n->as_array();
    if (!arr)
      Reader(path_, root_, "").Fail(n, section, std::string("expected [[") + section + "]] tables");
    std::size_t index = 0;
    for (const auto& e : *arr) {
      const toml::table* t = e.as_table();
      if (!t) Reader(path_, root_, "").Fail(&e, section, "expected a table");
      fn(*t, std::string(section) + "[" + std::to_string(index) + "].", index);
      ++index;
    }
  }

  void Unique(Reader& r, const toml::table& t, const std::string& kind, const std::string& name) {
    if (!names_.insert(kind + "/" + name).second)
      r.Fail(t.get("name"), "name", "'" + name + "' is used twice");
  }

  void ReadActing(const toml::table& t, const std::string& prefix) {
    ActingBlock a;
    DomainDefaults(*domain_, a);
    Reader r(path_, t, prefix);
    r.Required("name");
    r.Name("name", a.name);
    Unique(r, t, "acting", a.name);
    r.String("file", a.file);
    r.String("learner", a.learner, AsSet(LearnerNames()));
    DomainLearnerDefaults(*domain_, a);
    r.String("features", a.features, AsSet(ViewNames(*domain_)));
    r.Int("episodes", a.episodes, 1, 100000000);
    r.Int("count", a.count, 1, 100000);
    r.Int("eval_games", a.eval_games, 1, 1000000);
    r.String("select", a.select, {"each", "best"});
    ReadLearnerParams(r, a.params);
    r.NoOthers();
    if (!a.file.empty()) ReadGivenPolicy(r, t, a);
    c_.acting.push_back(a);
  }

  void ReadGivenPolicy(Reader& r, const toml::table& t, ActingBlock& a) const {
    // relative to the experiment file, so experiments travel with their policies
    std::filesystem::path f(a.file);
    if (f.is_relative()) f = std::filesystem::path(path_).parent_path() / f;
    try {
      a.file_text = ReadTextFile(f.string(), "policy file");
    } catch (const Error& e) {
      // "cannot open", or larger than ReadTextFile's cap: said after the key's own name
      const std::string why = e.what();
      r.Fail(t.get("file"), "file",
             "'" + Shorten(a.file) + "': " +
                 (why.find("larger than") != std::string::npos ? why.substr(why.rfind(": ") + 2)
                                                               : "cannot open the policy file"));
    }
    // its domain, view and size are checked now, once, not in every job that would use it
    try {
      const Policy given = ParsePolicy(a.file_text, a.file, {}, FileDomains());
      CheckPolicyFits(*domain_, given, a.file);
      a.features = given.features;
    } catch (const Error& e) {
      r.Fail(t.get("file"), "file", e.what());
    }
    a.count = 1;
  }

  // A [[teacher]] block, read straight into its TeacherTrainingSpec: the teacher's own
  // settings start from its kind's training defaults, the same as ltt train-teacher's.
  void ReadTeacher(const toml::table& t, const std::string& prefix, const ArmSource* source) {
    TeacherBlock b;
    TeacherTrainingSpec& s = b.training;
    std::string student = domain_->default_student();
    Reader r(path_, t, prefix, source);
    r.Required("name");
    r.Required("acting");
    r.Name("name", b.name);
    Unique(r, t, "teacher", b.name);
    r.String("kind", s.kind, AsSet(LearnedTeacherNames()));
    const TeacherEntry& entry = FindTeacherEntry(s.kind, "kind");
    s.options = entry.training_defaults();
    ReadIntention(r, s.intention);
    r.String("student", student);
    r.String("acting", b.acting);
    r.Int("sessions", s.sessions, 1, 10000000);
    r.Int("horizon", s.horizon, 1, 100000000);
    r.Int("span", s.zimmer_span, 1, 100000000);
    r.Int("budget", s.budget, 1, 100000000);
    const char* const epsilon = LearnerParamFieldOf(&LearnerParams::epsilon).key.data();
    r.Double(epsilon, s.epsilon_start, 0, 1);
    ReadTeachingOptions(r, s.options);
    // the tiled teacher (Zimmer's) explores at a constant rate, its own default unless
    // given; the others decay from epsilon_start and their learner's own rate stays 0
    if (s.options.tiled() && !t.contains(epsilon))
      s.epsilon_start = entry.training_defaults().params.epsilon;
    s.options.params.epsilon = s.options.tiled() ? s.epsilon_start : 0.0;
    r.Int("candidates", b.selection.candidates, 1, 1000);
    r.Int("validation_trials", b.selection.validation_trials, 1, 1000);
    b.selection.protocol.episodes = c_.episodes;
    r.NoOthers();
    try {
      s.student = StudentSpec::Parse(student, *domain_);
    } catch (const Error& e) {
      r.Fail(t.get("student"), "student", e.what());
    }
    if (!c_.FindActing(b.acting))
      r.Fail(t.get("acting"), "acting", "'" + b.acting + "': no [[acting]] with that name");
    if (entry.needs_intention && !IsKnown(s.intention))
      r.Fail(t.get("intention"), "intention",
             s.kind + " needs the student's intended action: use \"known\"");
    c_.teachers.push_back(b);
  }

  // an [[acting]] block's learner parameters, each by its schema's key; an open lower bound
  // (alpha's) reads as 1e-12
  static void ReadLearnerParams(Reader& r, LearnerParams& p) {
    for (const LearnerParamField& f : LearnerParamFields())
      r.Double(f.key.data(), p.*f.member, f.lo_open ? 1e-12 : f.lo, f.hi);
  }

  // the teacher's own learner and teaching state, as [[teacher]] keys; its epsilon key is
  // the training's epsilon_start, read with the training
  static void ReadTeachingOptions(Reader& r, LearnedTeacherConfig& o) {
    for (double LearnerParams::*member :
         {&LearnerParams::alpha, &LearnerParams::gamma, &LearnerParams::lambda})
      r.Double(LearnerParamFieldOf(member).key.data(), o.params.*member, 0, 1);
    r.DoubleOrAuto("gap_feature", o.gap_scale, 0, 1e9, kAutoGapScale);
    r.Bool("acting_state", o.acting_state);
    r.Bool("budget_feature", o.budget_feature);
    std::string value_form = TeachingValueFormName(o.value_form);
    r.String("value_form", value_form, {"separate", "shared", "afterstate", "tiled"});
    o.value_form = ParseTeachingValueForm(value_form);
    r.Int("budget_tiles", o.budget_tiles, 0, kMaxBudgetTiles);
    r.Int("tilings", o.tilings, 1, 64);
    r.Int("episode_bins", o.episode_bins, 1, 100000);
    r.Int("advice_bins", o.advice_bins, 1, 100000);
    r.Bool("keep_best", o.keep_best);
    std::string intention_feature = o.intention_one_hot ? "one-hot" : "indicator";
    r.String("intention_feature", intention_feature, {"indicator", "one-hot"});
    o.intention_one_hot = intention_feature == "one-hot";
  }

  static void ReadIntention(Reader& r, Intention& out) {
    std::string text = IntentionName(out);
    r.String("intention", text, {"known", "unknown"});
    out = ParseIntention(text);
  }

  // An [[arm]] block, read straight into its TrialSpec.
  void ReadArm(const toml::table& t, const std::string& prefix, const ArmSource* source) {
    ArmBlock a;
    TrialSpec& trial = a.trial;
    std::string student = domain_->default_student();
    Reader r(path_, t, prefix, source);
    r.Required("name");
    r.Name("name", a.name);
    Unique(r, t, "arm", a.name);
    // the store keys prerequisite jobs as acting/NAME, select/NAME and teacher/NAME: an arm
    // must not collide
    if (a.name.rfind("acting/", 0) == 0 || a.name.rfind("teacher/", 0) == 0 ||
        a.name.rfind("select/", 0) == 0)
      r.Fail(t.get("name"), "name",
             "'" + a.name + "': arm names may not start with acting/, select/ or teacher/");
    r.String("panel", a.panel);
    r.String("student", student);
    r.String("teacher", trial.teacher);
    r.String("learned", a.learned);
    r.String("acting", a.acting);
    r.Bool("acting_per_trial", a.acting_per_trial);
    r.Int("budget", trial.budget, 0, 100000000);
    ReadIntention(r, trial.intention);
    r.Bool("update_acting", trial.update_acting);
    r.NoOthers();
    try {
      trial.student = StudentSpec::Parse(student, *domain_);
    } catch (const Error& e) {
      r.Fail(t.get("student"), "student", e.what());
    }
    trial.protocol = Protocol();
    CheckArm(r, t, a);
    c_.arms.push_back(a);
  }

  TrainingProtocol Protocol() const {
    TrainingProtocol p;
    p.episodes = c_.episodes;
    p.eval_every = c_.eval_every;
    p.eval_games = c_.eval_games;
    return p;
  }

  // what an arm names exists and fits together
  void CheckArm(const Reader& r, const toml::table& t, const ArmBlock& a) const {
    const std::string& teacher = a.trial.teacher;
    TeacherSpec spec;
    try {
      spec = ParseTeacherSpec(teacher);
    } catch (const Error& e) {
      r.Fail(t.get("teacher"), "teacher", e.what());
    }
    if (spec.name != "none" && a.acting.empty())
      r.Fail(t.get("teacher"), "acting",
             "missing: teacher '" + teacher + "' needs an acting policy");
    // checked for every teacher: a trial loads the named policy even when it gives no advice
    if (!a.acting.empty() && !c_.FindActing(a.acting))
      r.Fail(t.get("acting"), "acting", "'" + a.acting + "': no [[acting]] with that name");
    if (const ActingBlock* ab = c_.FindActing(a.acting);
        ab && a.acting_per_trial && ab->select == "best")
      r.Fail(t.get("acting_per_trial"), "acting_per_trial",
             "true: [[acting]] '" + a.acting +
                 "' has select = \"best\", one policy for every trial (set acting_per_trial = "
                 "false, or select = \"each\" there)");
    if (!spec.learned() && !a.learned.empty() && !c_.FindTeacher(a.learned))
      r.Fail(t.get("learned"), "learned", "'" + a.learned + "': no [[teacher]] with that name");
    if (spec.learned()) {
      const TeacherBlock* tb = c_.FindTeacher(a.learned);
      if (!tb)
        r.Fail(t.get("learned"), "learned",
               "'" + a.learned + "': teacher '" + teacher +
                   "' needs learned = the name of a [[teacher]]");
      if (tb->training.kind != spec.name)
        r.Fail(t.get("learned"), "learned",
               "'" + a.learned + "' is a " + tb->training.kind + " teacher, the arm's teacher is " +
                   spec.name);
    }
    if (spec.needs_intention() && !IsKnown(a.trial.intention))
      r.Fail(t.get("teacher"), "intention",
             "teacher '" + teacher +
                 "' needs the student's intended action: set intention = \"known\"");
    const ActingBlock* acting_block = c_.FindActing(a.acting);
    const ViewInfo* acting_view =
        acting_block ? domain_->FindView(acting_block->features) : nullptr;
    if (acting_view && spec.entry->dense_acting && acting_view->sparse)
      r.Fail(t.get("teacher"), "teacher",
             "'" + teacher + "' reads the acting policy's feature values, and view '" +
                 acting_view->name + "' of " + domain_->name() +
                 " is sparse: use a teacher that reads only Q-values");
  }

  // every job is planned (and later stored) as a record: bounded, so a typo in a size is an
  // error naming it, not an exhausted memory
  void CheckSize() const {
    if (c_.arms.empty() && c_.acting.empty() && c_.teachers.empty())
      throw Error(path_ +
                  ": nothing to run: add [[arm]], [[matrix]], [[acting]] or [[teacher]] "
                  "tables");
    const auto trials =
        static_cast<std::int64_t>(c_.trials) * static_cast<std::int64_t>(c_.arms.size());
    std::int64_t jobs = trials + static_cast<std::int64_t>(c_.teachers.size());
    for (const ActingBlock& a : c_.acting) jobs += a.count;
    if (jobs > kMaxJobs)
      throw Error(path_ + ": " + std::to_string(jobs) + " jobs (experiment.trials " +
                  std::to_string(c_.trials) + " x " + std::to_string(c_.arms.size()) +
                  " [[arm]] tables, and the [[acting]] and [[teacher]] jobs): expected at most " +
                  std::to_string(kMaxJobs) + "; split the experiment or use fewer trials");
  }

  // the resolved config, as stored with the results; policy files enter by content, and
  // [[matrix]] blocks as the arms they made
  void Resolve() {
    toml::table resolved = root_;
    if (auto* arr = resolved["acting"].as_array())
      for (std::size_t i = 0; i < arr->size(); ++i)
        if (auto* t = (*arr)[i].as_table(); t && t->contains("file"))
          t->insert_or_assign("file_digest", HexDigest(c_.acting[i].file_text));
    if (!c_.scale.empty()) resolved["experiment"].as_table()->insert_or_assign("scale", c_.scale);
    std::ostringstream text;
    text << resolved;
    c_.resolved_text = text.str() + "\n";
    c_.hash = HexDigest(c_.resolved_text);
  }

  std::string path_;
  toml::table root_;
  std::vector<ArmSource> sources_;  // one per [[arm]] when the file has [[matrix]] blocks
  // one per [[teacher]] when the file has [[teacher_matrix]] blocks
  std::vector<ArmSource> teacher_sources_;
  ExperimentConfig c_;
  std::shared_ptr<const Domain> domain_;
  std::set<std::string> names_;  // "kind/name" of every block read, for duplicates
};

}  // namespace

ExperimentConfig LoadExperiment(const std::string& path, const std::string& scale,
                                const std::vector<std::string>& overrides) {
  return Loader(path, scale).Load(overrides);
}

}  // namespace ltt
