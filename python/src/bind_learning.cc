// Learners, teachers and teaching trials from Python. The built-in ones are made by
// registry name through the same spec parsers as the command line (so a bad parameter gives
// the same one-line error); teachers and students written in Python subclass ltt.Teacher
// and ltt.Student, whose C++ sides below forward the teaching run's calls to Python.
//
// Threads: a trial of built-in parts runs without the GIL; a trial with a Python part keeps
// it for the whole run, so the callbacks need no hand-over and an exception raised in one
// travels out of run_trial as itself.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "ltt/core/error.h"
#include "ltt/learn/agent.h"
#include "ltt/learn/learner_param_schema.h"
#include "ltt/learn/policy_file.h"
#include "ltt/learn/training.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/student_spec.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"

namespace py = pybind11;

namespace ltt::python {
namespace {

// ---- conversions -------------------------------------------------------------------------

// One value of a keyword argument as a spec text writes it: repr keeps a float exact.
std::string SpecValue(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value))
    throw Error("a parameter's value is a number or a text, not " +
                py::repr(value).cast<std::string>());
  if (py::hasattr(value, "__fspath__"))
    return py::str(value.attr("__fspath__")()).cast<std::string>();
  return py::repr(value).cast<std::string>();
}

// "key=value,key=value" of keyword arguments, in the order given; a learner parameter's key
// may end in '_' (lambda_ stands for lambda, a Python keyword).
std::string SpecParams(const py::kwargs& params) {
  std::string text;
  for (const auto& [key, value] : params) {
    std::string k = key.cast<std::string>();
    if (k.size() > 1 && k.back() == '_' && FindLearnerParamField(k.substr(0, k.size() - 1)))
      k.pop_back();
    if (!text.empty()) text += ",";
    text += k + "=" + SpecValue(value);
  }
  return text;
}

std::string PathText(const py::handle& path) {
  if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

py::array_t<double> Copy(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// An observation as a fresh array the caller may keep: dense rows (actions x features,
// float64), or for a binary sparse view the indices of each row's active features
// (actions x active per row, int32).
py::array ObservationArray(const Observation& obs) {
  const auto n = static_cast<py::ssize_t>(obs.num_actions());
  if (obs.sparse()) {
    const auto k = static_cast<py::ssize_t>(obs.active_per_row());
    py::array_t<std::int32_t> out({n, k});
    std::int32_t* data = out.mutable_data();
    for (int i = 0; i < obs.num_actions(); ++i)
      for (int j : obs.active(i)) *data++ = j;
    return out;
  }
  const auto f = static_cast<py::ssize_t>(obs.num_features());
  py::array_t<double> out({n, f});
  double* data = out.mutable_data();
  for (int i = 0; i < obs.num_actions(); ++i)
    for (double v : obs.features(i)) *data++ = v;
  return out;
}

// ---- learners ----------------------------------------------------------------------------

// A registered learner with what it was made for: the domain and the view it looks through.
struct LearnerHandle {
  std::shared_ptr<const Domain> domain;
  std::string view;
  std::unique_ptr<Learner> learner;
  long episodes = 0;  // training episodes behind the weights (ltt.train)
  std::uint64_t seed = 0;
};

std::shared_ptr<LearnerHandle> MakeLearnerHandle(const std::string& algorithm,
                                                 const std::string& domain_spec,
                                                 const std::optional<std::string>& view,
                                                 const py::kwargs& params) {
  auto h = std::make_shared<LearnerHandle>();
  h->domain = MakeDomain(domain_spec);
  std::string text = algorithm + ":" + view.value_or(h->domain->default_view());
  const std::string extra = SpecParams(params);
  if (!extra.empty()) text += ":" + extra;
  const StudentSpec spec = StudentSpec::Parse(text, *h->domain);
  spec.params.Validate();
  h->view = spec.features;
  h->learner = MakeRegisteredLearner(spec.algorithm, h->domain->FindView(h->view)->features,
                                     spec.params, spec.form);
  return h;
}

Policy PolicyOf(const LearnerHandle& h) {
  Policy p = Policy::FromLearner(*h.learner, h.view);
  p.domain = h.domain->name();
  p.episodes = h.episodes;
  p.seed = h.seed;
  return p;
}

std::shared_ptr<LearnerHandle> LearnerOfPolicy(const Policy& policy) {
  auto h = std::make_shared<LearnerHandle>();
  h->domain = MakeDomain(policy.domain);
  h->view = policy.features;
  h->learner = LearnerFromPolicy(*h->domain, policy);
  h->episodes = policy.episodes;
  h->seed = policy.seed;
  return h;
}

// Trains a learner alone, as `ltt train` does: the trial seed's streams, greedy evaluations
// every eval_every episodes when asked.
// The sizes a trial takes from Python, bounded as the command line bounds them (ltt teach).
constexpr long long kMostEpisodes = 100000000, kMostBudget = 100000000, kMostEvalGames = 100000;

std::shared_ptr<LearnerHandle> TrainLearner(const std::string& domain_spec, py::object student,
                                            const py::object& episodes_given, std::uint64_t seed,
                                            const py::object& eval_every_given,
                                            const py::object& eval_games_given) {
  const int episodes =
      static_cast<int>(WholeArg(episodes_given, "train: episodes", 0, kMostEpisodes));
  const int eval_every =
      static_cast<int>(WholeArg(eval_every_given, "train: eval_every", 0, kMostEpisodes));
  const int eval_games =
      static_cast<int>(WholeArg(eval_games_given, "train: eval_games", 1, kMostEvalGames));
  std::shared_ptr<LearnerHandle> h;
  if (py::isinstance<py::str>(student)) {
    const auto domain = MakeDomain(domain_spec);
    const StudentSpec spec = StudentSpec::Parse(student.cast<std::string>(), *domain);
    h = std::make_shared<LearnerHandle>();
    h->domain = domain;
    h->view = spec.features;
    h->learner = MakeRegisteredLearner(spec.algorithm, domain->FindView(h->view)->features,
                                       spec.params, spec.form);
  } else if (py::isinstance<LearnerHandle>(student)) {
    h = student.cast<std::shared_ptr<LearnerHandle>>();
    if (h->domain->name() != MakeDomain(domain_spec)->name())
      throw Error("train: a learner for " + h->domain->name() + ", asked to train on " +
                  domain_spec);
  } else {
    throw Error("train: expected a student spec text (\"q:table\") or an ltt.Learner, got " +
                py::repr(student).cast<std::string>());
  }
  if (episodes < 0) throw Error("episodes " + std::to_string(episodes) + ": expected >= 0");
  {
    py::gil_scoped_release unlocked;
    std::unique_ptr<Environment> env = h->domain->MakeEnvironment({h->view});
    Student agent(*h->learner, 0);
    const RunSeeds seeds{seed};
    Rng rng(seeds.Exploration());
    TrainingProtocol protocol;
    protocol.episodes = episodes;
    protocol.eval_every = eval_every;
    protocol.eval_games = eval_games;
    Train(*env, agent, protocol, seeds, rng);
  }
  if (!h->learner->q().AllFinite())
    throw Error("training diverged: a weight is NaN or infinite (seed " + std::to_string(seed) +
                ")");
  h->episodes += episodes;
  h->seed = seed;
  return h;
}

// ---- students written in Python ------------------------------------------------------------

// The C++ side of ltt.Student: a Learner whose values come from Python. Python evaluates
// each state (start_episode, step return its Q-values); the choice is made here exactly as
// the built-in learners make it, greedy (first maximum) or, while training, a uniform
// action with probability epsilon from the trial's seeded stream, so a Python student is as
// reproducible as a C++ one and its intention and values reach the teacher.
class StudentBase : public Learner {
 public:
  StudentBase(std::optional<std::string> view, double epsilon)
      : Learner(0, WithEpsilon(epsilon)), view_(std::move(view)) {}

  std::string_view algorithm() const override { return "python"; }
  const std::optional<std::string>& view() const { return view_; }
  double epsilon() const { return params_.epsilon; }
  void set_epsilon(double epsilon) { params_ = WithEpsilon(epsilon); }

  void StartEpisode(const Observation& first, bool test, Rng& rng) override {
    test_ = test;
    current_.CopyFrom(first);
    Choose(CallStart(ObservationArray(first), test), rng);
  }
  void AfterStep(double reward, const Observation* next, Rng& rng) override {
    if (next == nullptr) {
      CallStep(executed_, reward, py::none(), test_);
      return;
    }
    py::object values = CallStep(executed_, reward, ObservationArray(*next), test_);
    current_.CopyFrom(*next);
    Choose(values, rng);
  }

  virtual py::object CallStart(py::array obs, bool test) = 0;
  virtual py::object CallStep(int executed, double reward, py::object next, bool test) = 0;

 private:
  static LearnerParams WithEpsilon(double epsilon) {
    LearnerParams p;
    p.epsilon = epsilon;
    p.Validate();
    return p;
  }

  void Choose(const py::object& values, Rng& rng) {
    const int n = current_.num_actions();
    const auto q = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!q || q.ndim() != 1 || q.shape(0) != n)
      throw Error("a Python student returns one Q-value per action of the state (" +
                  std::to_string(n) + " here), got " + py::repr(values).cast<std::string>());
    const double* data = q.data();
    best_ = 0;
    for (int i = 0; i < n; ++i) {
      q_values_[static_cast<std::size_t>(i)] = data[i];
      if (data[i] > q_values_[static_cast<std::size_t>(best_)]) best_ = i;
    }
    // the same draws as Learner::Evaluate: a number only while training
    chosen_ = best_;
    if (!test_ && rng.Uniform() < params_.epsilon)
      chosen_ = static_cast<int>(rng.Below(static_cast<std::uint32_t>(n)));
    executed_ = chosen_;
  }

  std::optional<std::string> view_;
};

class PyStudent final : public StudentBase {
 public:
  using StudentBase::StudentBase;
  py::object CallStart(py::array obs, bool test) override {
    PYBIND11_OVERRIDE_PURE_NAME(py::object, StudentBase, "start_episode", CallStart, obs, test);
  }
  py::object CallStep(int executed, double reward, py::object next, bool test) override {
    PYBIND11_OVERRIDE_PURE_NAME(py::object, StudentBase, "step", CallStep, executed, reward, next,
                                test);
  }
};

// ---- teachers ------------------------------------------------------------------------------

// What a Python teacher's should_advise sees: the advice context of one decision, readable
// only during that call (its numbers describe a state the run has moved on from afterwards).
// Arrays are copies, made when first read.
class ContextView {
 public:
  void Set(const AdviceContext* c, Rng* rng) {
    c_ = c;
    rng_ = rng;
  }
  const AdviceContext& c() const {
    if (!c_)
      throw Error("an advice context is valid only during the should_advise call it was given to");
    return *c_;
  }
  py::array_t<double> acting_features() const {
    const Observation& obs = c().acting;
    if (obs.sparse())
      throw Error(
          "context.acting_features: the acting policy's view is binary sparse; read "
          "context.values instead");
    py::array_t<double> out({static_cast<py::ssize_t>(obs.num_actions()),
                             static_cast<py::ssize_t>(obs.num_features())});
    double* data = out.mutable_data();
    for (int i = 0; i < obs.num_actions(); ++i)
      for (double v : obs.features(i)) *data++ = v;
    return out;
  }
  py::array_t<double> values() const {
    const ActingValues& v = c().values;
    return Copy({v.q.data(), static_cast<std::size_t>(v.num_actions)});
  }
  double random() const {
    c();
    return rng_->Uniform();
  }

 private:
  const AdviceContext* c_ = nullptr;
  Rng* rng_ = nullptr;
};

// The C++ side of ltt.Teacher. Made by name it is a registered teacher's spec, and each
// trial makes that teacher afresh from it, exactly as the command line would; subclassed in
// Python it is the teacher itself, its methods called by the run (PyTeacher).
class TeacherBase : public Teacher {
 public:
  TeacherBase() = default;
  explicit TeacherBase(TeacherSpec spec) : spec_(std::move(spec)) {}

  const std::optional<TeacherSpec>& spec() const { return spec_; }
  std::string name() const override { return spec_ ? spec_->name : "python"; }
  bool spec_needs_intention() const { return spec_ && spec_->needs_intention(); }
  bool ShouldAdvise(const AdviceContext& /*context*/, Rng& /*rng*/) override {
    throw Error("teacher '" + name() + "' defines no should_advise(context)");
  }

 private:
  std::optional<TeacherSpec> spec_;
};

class PyTeacher final : public TeacherBase {
 public:
  using TeacherBase::TeacherBase;

  std::string name() const override {
    py::gil_scoped_acquire gil;
    return py::type::of(Self()).attr("__name__").cast<std::string>();
  }
  bool needs_intention() const override {
    py::gil_scoped_acquire gil;
    return Self().attr("needs_intention").cast<bool>();
  }
  bool ShouldAdvise(const AdviceContext& c, Rng& rng) override {
    py::gil_scoped_acquire gil;
    const py::function f = py::get_override(static_cast<const TeacherBase*>(this), "should_advise");
    if (!f) return TeacherBase::ShouldAdvise(c, rng);
    if (!context_) context_ = py::cast(ContextView{});
    ContextView& view = context_.cast<ContextView&>();
    view.Set(&c, &rng);
    // invalidated also when Python raises, so a context kept past its call cannot be read
    struct Reset {
      ContextView& v;
      ~Reset() { v.Set(nullptr, nullptr); }
    } reset{view};
    const py::object answer = f(context_);
    return PyObject_IsTrue(answer.ptr()) == 1;
  }
  void BeginStudentEpisode(int episode) override {
    PYBIND11_OVERRIDE_NAME(void, TeacherBase, "begin_episode", BeginStudentEpisode, episode);
  }
  void AfterDecision(int executed, bool advised) override {
    PYBIND11_OVERRIDE_NAME(void, TeacherBase, "after_decision", AfterDecision, executed, advised);
  }
  void AfterStudentStep(double reward, bool episode_end) override {
    PYBIND11_OVERRIDE_NAME(void, TeacherBase, "after_step", AfterStudentStep, reward, episode_end);
  }
  void EndStudentEpisode(double score) override {
    PYBIND11_OVERRIDE_NAME(void, TeacherBase, "end_episode", EndStudentEpisode, score);
  }
  void EndSession() override {
    PYBIND11_OVERRIDE_NAME(void, TeacherBase, "end_session", EndSession);
  }

 private:
  py::object Self() const { return py::cast(static_cast<const TeacherBase*>(this)); }
  py::object context_;
};

// ---- trials --------------------------------------------------------------------------------

// The acting policy of a trial from what Python passed: a path, a Policy or a Learner.
std::optional<Policy> ActingOf(const py::object& acting) {
  if (acting.is_none()) return std::nullopt;
  if (py::isinstance<Policy>(acting)) return acting.cast<Policy>();
  if (py::isinstance<LearnerHandle>(acting)) return PolicyOf(acting.cast<const LearnerHandle&>());
  return ReadPolicy(PathText(acting), {}, FileDomains());
}

py::dict Columns(const TeachingTrialResult& r) {
  const auto points = static_cast<py::ssize_t>(r.curve.size());
  const auto count = static_cast<py::ssize_t>(r.episodes.size());
  py::array_t<std::int32_t> c_episodes(points), c_advice(points), e_episode(count), e_length(count),
      e_advice(count);
  py::array_t<double> c_mean(points), c_sd(points), e_score(count);
  // the advice spent before each evaluation, as the runner stores it
  int advice = 0;
  std::size_t next = 0;
  for (std::size_t i = 0; i < r.curve.size(); ++i) {
    const EvaluationPoint& p = r.curve[i];
    while (next < r.episodes.size() && static_cast<int>(next) < p.episodes)
      advice += r.episodes[next++].advice;
    c_episodes.mutable_at(static_cast<py::ssize_t>(i)) = p.episodes;
    c_mean.mutable_at(static_cast<py::ssize_t>(i)) = p.mean_score;
    c_sd.mutable_at(static_cast<py::ssize_t>(i)) = p.sd_score;
    c_advice.mutable_at(static_cast<py::ssize_t>(i)) = advice;
  }
  for (std::size_t e = 0; e < r.episodes.size(); ++e) {
    const auto i = static_cast<py::ssize_t>(e);
    e_episode.mutable_at(i) = static_cast<std::int32_t>(e + 1);
    e_score.mutable_at(i) = r.episodes[e].score;
    e_length.mutable_at(i) = r.episodes[e].length;
    e_advice.mutable_at(i) = r.episodes[e].advice;
  }
  py::dict curve, episodes, out;
  curve["episodes"] = c_episodes;
  curve["mean_score"] = c_mean;
  curve["sd_score"] = c_sd;
  curve["advice_used"] = c_advice;
  episodes["episode"] = e_episode;
  episodes["score"] = e_score;
  episodes["length"] = e_length;
  episodes["advice"] = e_advice;
  out["curve"] = curve;
  out["episodes"] = episodes;
  out["advice_used"] = r.advice_used;
  out["budget_finish_episode"] =
      r.budget_finish_episode ? py::object(py::int_(*r.budget_finish_episode)) : py::none();
  out["average_score"] = r.average_score;
  out["mean_training_score"] = r.mean_training_score;
  out["diverged"] = r.diverged;
  return out;
}

py::dict RunTrialFromPython(const std::string& domain_spec, const py::object& student,
                            const py::object& teacher, const py::object& acting_object,
                            const py::object& budget_given, const py::object& episodes_given,
                            const py::object& eval_every_given, const py::object& eval_games_given,
                            bool intention, std::uint64_t seed, bool update_acting) {
  const int budget = static_cast<int>(WholeArg(budget_given, "budget", 0, kMostBudget));
  const int episodes =
      static_cast<int>(WholeArg(episodes_given, "protocol: episodes", 1, kMostEpisodes));
  const int eval_every =
      static_cast<int>(WholeArg(eval_every_given, "protocol: eval_every", 0, kMostEpisodes));
  const int eval_games =
      static_cast<int>(WholeArg(eval_games_given, "protocol: eval_games", 1, kMostEvalGames));
  TrialSpec c;
  c.domain = MakeDomain(domain_spec);
  TrialParts parts;
  bool python_part = false;
  // the student: a spec, a registered learner (trained in place) or a Python student
  if (py::isinstance<py::str>(student)) {
    c.student = StudentSpec::Parse(student.cast<std::string>(), *c.domain);
  } else if (py::isinstance<LearnerHandle>(student)) {
    auto& h = student.cast<LearnerHandle&>();
    if (h.domain->name() != c.domain->name())
      throw Error("student: a learner for " + h.domain->name() + ", the trial is on " +
                  c.domain->name());
    c.student.features = h.view;
    c.student.text = std::string(h.learner->algorithm()) + ":" + h.view;
    parts.student = h.learner.get();
  } else if (py::isinstance<StudentBase>(student)) {
    auto& s = student.cast<StudentBase&>();
    c.student.features = s.view().value_or(c.domain->default_view());
    c.student.text = py::type::of(student).attr("__name__").cast<std::string>();
    parts.student = &s;
    python_part = true;
    if (py::hasattr(student, "begin_trial")) student.attr("begin_trial")(seed);
  } else {
    throw Error(
        "student: expected a spec text (\"sarsa:custom\"), an ltt.Learner or an "
        "ltt.Student, got " +
        py::repr(student).cast<std::string>());
  }
  // the teacher: a spec text, one made by name, or a Python teacher
  if (py::isinstance<py::str>(teacher)) {
    c.teacher = teacher.cast<std::string>();
  } else if (py::isinstance<TeacherBase>(teacher)) {
    auto& t = teacher.cast<TeacherBase&>();
    if (t.spec()) {
      c.teacher = t.spec()->text;
    } else {
      parts.teacher = &t;
      python_part = true;
    }
  } else {
    throw Error("teacher: expected a spec text (\"importance:t=200\") or an ltt.Teacher, got " +
                py::repr(teacher).cast<std::string>());
  }
  const std::optional<Policy> acting = ActingOf(acting_object);
  if (acting) {
    if (acting->domain != c.domain->name())
      throw Error("acting policy: a policy for " + acting->domain + ", the trial is on " +
                  c.domain->name());
    c.acting = &*acting;
  }
  c.budget = budget;
  c.intention = IntentionOf(intention);
  c.protocol.episodes = episodes;
  c.protocol.eval_every = eval_every;
  c.protocol.eval_games = eval_games;
  c.update_acting = update_acting;
  TeachingTrialResult r;
  if (python_part) {
    r = RunTrial(c, seed, parts);
  } else {
    py::gil_scoped_release unlocked;
    r = RunTrial(c, seed, parts);
  }
  return Columns(r);
}

// ltt.Policy and ltt.load_policy: a policy file's weights and parameters
void BindPolicies(py::module_& m) {
  py::class_<Policy>(m, "Policy",
                     "A learner's weights as a policy file holds them (ltt.load_policy, "
                     "Learner.policy()).")
      .def_readonly("domain", &Policy::domain, "The domain the policy was trained on.")
      .def_readonly("view", &Policy::features, "The feature view its weights are over.")
      .def_readonly("algorithm", &Policy::algorithm, "The learning algorithm (sarsa, q, r).")
      .def_readonly("bias", &Policy::bias, "The bias weight.")
      .def_readonly("episodes", &Policy::episodes, "The training episodes behind it.")
      .def_readonly("seed", &Policy::seed, "The seed it was trained with.")
      .def_property_readonly(
          "weights", [](const Policy& p) { return Copy(p.weights); },
          "The weights, a numpy copy (one per feature).")
      .def("learner", &LearnerOfPolicy, "A learner with these weights and parameters.")
      .def(
          "save", [](const Policy& p, const py::object& path) { WritePolicy(PathText(path), p); },
          py::arg("path"), "Writes the policy file that ltt.load_policy and the CLI read.")
      .def("__repr__", [](const Policy& p) {
        return "<ltt.Policy " + p.domain + " " + p.features + " " + p.algorithm + ", " +
               std::to_string(p.weights.size()) + " weights>";
      });
  m.def(
      "load_policy",
      [](const py::object& path) { return ReadPolicy(PathText(path), {}, FileDomains()); },
      py::arg("path"), "Reads a policy file (either format); errors name the file and line.");
}

// ltt.Learner and ltt.train: the registered learners, made by name or from a policy
void BindLearners(py::module_& m) {
  py::class_<LearnerHandle, std::shared_ptr<LearnerHandle>>(
      m, "Learner",
      "A registered learner: Learner(algorithm, domain='pacman', view=None, **params) with "
      "the domain's defaults for the algorithm; params alpha, epsilon, gamma, lambda_ (or "
      "'lambda'), beta.")
      .def(py::init(&MakeLearnerHandle), py::arg("algorithm"), py::arg("domain") = "pacman",
           py::arg("view") = py::none(),
           "A learner of the algorithm with the domain's defaults and the given parameters.")
      .def_property_readonly(
          "algorithm", [](const LearnerHandle& h) { return std::string(h.learner->algorithm()); },
          "The learning algorithm (sarsa, q, r).")
      .def_property_readonly(
          "domain", [](const LearnerHandle& h) { return h.domain->name(); },
          "The domain it learns in.")
      .def_property_readonly(
          "view", [](const LearnerHandle& h) { return h.view; },
          "The feature view its weights are over.")
      .def_property_readonly(
          "weights", [](const LearnerHandle& h) { return Copy(h.learner->q().weights()); },
          "The weights, a numpy copy (one per feature).")
      .def_property_readonly(
          "bias", [](const LearnerHandle& h) { return h.learner->q().bias(); }, "The bias weight.")
      .def_property_readonly(
          "rho", [](const LearnerHandle& h) { return h.learner->rho(); },
          "R-learning's average-reward estimate (0 for the other algorithms).")
      .def_property_readonly(
          "episodes", [](const LearnerHandle& h) { return h.episodes; },
          "The training episodes it has had.")
      .def_property_readonly(
          "params",
          [](const LearnerHandle& h) {
            const LearnerParams& p = h.learner->params();
            py::dict d;
            for (const LearnerParamField& f : LearnerParamFields())
              d[py::str(std::string(f.key))] = p.*f.member;
            return d;
          },
          "Its parameters: alpha, epsilon, gamma, lambda, beta.")
      .def("policy", &PolicyOf, "The weights as a Policy (what save writes).")
      .def(
          "save",
          [](const LearnerHandle& h, const py::object& path) {
            WritePolicy(PathText(path), PolicyOf(h));
          },
          py::arg("path"), "Writes a policy file that ltt.load_policy and the CLI read.")
      .def("__repr__", [](const LearnerHandle& h) {
        return "<ltt.Learner " + std::string(h.learner->algorithm()) + " on " + h.domain->name() +
               ":" + h.view + ", " + std::to_string(h.episodes) + " episodes>";
      });

  m.def("train", &TrainLearner, py::arg("domain"), py::arg("student"), py::arg("episodes"),
        py::arg("seed") = 1, py::arg("eval_every") = 0, py::arg("eval_games") = 30,
        "Trains a learner alone as `ltt train` does and returns it (a spec text makes a fresh "
        "one; an ltt.Learner is trained further in place).");
}

// ltt.Student: the base of students written in Python
void BindStudents(py::module_& m) {
  py::class_<StudentBase, PyStudent>(
      m, "Student",
      "Base of students written in Python. Override start_episode(obs, test) and "
      "step(executed, reward, next_obs, test), each returning the Q-values of the state it "
      "was given (step: None at the end of an episode). ltt picks the action from them.")
      .def(py::init<std::optional<std::string>, double>(), py::arg("view") = py::none(),
           py::arg("epsilon") = 0.05,
           "A student over the view (None: the domain's) exploring with probability epsilon.")
      .def_property_readonly("view", &StudentBase::view,
                             "The feature view it observes (None: the domain's).")
      .def_property("epsilon", &StudentBase::epsilon, &StudentBase::set_epsilon,
                    "The probability of a uniform action while training.")
      .def_property_readonly("intended", &StudentBase::chosen,
                             "The action index chosen in the current state.")
      .def_property_readonly("greedy", &StudentBase::greedy,
                             "The first maximum of the Q-values of the current state.")
      .def(
          "begin_trial", [](StudentBase&, std::uint64_t) {}, py::arg("seed"),
          "Called once by run_trial with its seed, before the first episode.");
}

// ltt.AdviceContext and ltt.Teacher: what a teacher sees, and teachers by name or in Python
void BindTeachers(py::module_& m) {
  py::class_<ContextView>(m, "AdviceContext",
                          "One training decision as a Python teacher sees it, readable only "
                          "during the should_advise call it is given to.")
      .def_property_readonly("acting_features", &ContextView::acting_features,
                             "The state under the acting policy's view, actions x features "
                             "(dense views only).")
      .def_property_readonly("values", &ContextView::values,
                             "The acting policy's Q-value of each action.")
      .def_property_readonly(
          "greedy", [](const ContextView& v) { return v.c().values.best; },
          "The index of the first maximum of values (the advice, when advising).")
      .def_property_readonly(
          "worst", [](const ContextView& v) { return v.c().values.worst; },
          "The index of the first minimum of values.")
      .def_property_readonly(
          "gap", [](const ContextView& v) { return v.c().values.gap; },
          "values[greedy] - values[worst].")
      .def_property_readonly(
          "num_actions", [](const ContextView& v) { return v.c().values.num_actions; },
          "The legal actions of the state.")
      .def_property_readonly(
          "intended",
          [](const ContextView& v) -> py::object {
            const auto& i = v.c().intended;
            return i ? py::object(py::int_(*i)) : py::none();
          },
          "The student's intended action index when the trial has intention=True, else None.")
      .def_property_readonly(
          "budget_left", [](const ContextView& v) { return v.c().budget_left; },
          "The advice left in the budget.")
      .def_property_readonly(
          "budget_total", [](const ContextView& v) { return v.c().budget_total; },
          "The budget the trial started with.")
      .def_property_readonly(
          "student_episode", [](const ContextView& v) { return v.c().student_episode; },
          "The student's training episode (from 0).")
      .def_property_readonly(
          "episode_step", [](const ContextView& v) { return v.c().episode_step; },
          "The decision within the episode (from 0).")
      .def_property_readonly(
          "student_q", [](const ContextView& v) { return Copy(v.c().student_q); },
          "The student's own Q-value of each legal action (a numpy copy).")
      .def("random", &ContextView::random,
           "A uniform number in [0, 1) from the trial's seeded stream.");

  py::class_<TeacherBase, PyTeacher>(
      m, "Teacher",
      "Teacher(name, **params): a registered teacher (its parameters checked as on the command "
      "line). Subclass it and override should_advise(context) for a teacher of your own.")
      .def(py::init<>(), "A teacher of your own: override should_advise(context).")
      .def(py::init([](const std::string& name, const py::kwargs& params) {
             std::string text = name;
             const std::string extra = SpecParams(params);
             if (!extra.empty()) text += ":" + extra;
             return std::make_unique<TeacherBase>(ParseTeacherSpec(text));
           }),
           py::arg("name"), "A registered teacher by name, its parameters as keywords.")
      .def_property_readonly(
          "spec",
          [](const TeacherBase& t) -> py::object {
            if (!t.spec()) return py::none();
            return py::str(t.spec()->text);
          },
          "A registered teacher's spec text (None for a Python teacher).")
      .def_property_readonly(
          "name", [](const TeacherBase& t) { return t.TeacherBase::name(); },
          "The registered teacher's name (\"python\" for a teacher written in Python).")
      .def_property_readonly("needs_intention", &TeacherBase::spec_needs_intention,
                             "Whether trials must run with intention=True for this teacher.")
      .def(
          "begin_episode", [](TeacherBase&, int) {}, py::arg("episode"),
          "Called before each training episode (from 0); does nothing unless overridden.")
      .def(
          "after_decision", [](TeacherBase&, int, bool) {}, py::arg("action"), py::arg("advised"),
          "Called after each decision should_advise saw, with the index of the action executed "
          "there (in the context's order) and whether it was this teacher's advice; does "
          "nothing unless overridden.")
      .def(
          "after_step", [](TeacherBase&, double, bool) {}, py::arg("reward"),
          py::arg("episode_end"),
          "Called after each training step; does nothing unless overridden.")
      .def(
          "end_episode", [](TeacherBase&, double) {}, py::arg("score"),
          "Called after each training episode with its score; does nothing unless overridden.")
      .def(
          "end_session", [](TeacherBase&) {},
          "Called once when the trial ends; does nothing unless overridden.")
      .def("__repr__", [](const TeacherBase& t) {
        return t.spec() ? "<ltt.Teacher " + t.spec()->text + ">" : std::string("<ltt.Teacher>");
      });

  // run_trial's default budget, the one every trial has (teach/teaching_defaults.h)
}

// ltt.run_trial's entry point and its default budget
void BindTrials(py::module_& m) {
  m.attr("DEFAULT_BUDGET") = kDefaultBudget;
  m.def("_run_trial", &RunTrialFromPython, py::arg("domain"), py::arg("student"),
        py::arg("teacher"), py::arg("acting_policy"), py::arg("budget"), py::arg("episodes"),
        py::arg("eval_every"), py::arg("eval_games"), py::arg("intention"), py::arg("seed"),
        py::arg("update_acting"));
}

}  // namespace

void BindLearning(py::module_& m) {
  BindPolicies(m);
  BindLearners(m);
  BindStudents(m);
  BindTeachers(m);
  BindTrials(m);
}

}  // namespace ltt::python
