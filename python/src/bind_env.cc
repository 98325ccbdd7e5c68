// ltt._ltt._Env: the core of one environment of any registered domain, which ltt.Env (in
// python/ltt/_env.py) wraps as a Gymnasium environment (reset -> obs, info; step -> obs,
// reward, terminated, truncated, info). The observation has one fixed shape per environment,
// (kMaxActions, features) float32, the layout of ltt.make_vec: row a is the features of action
// id a, zero where a is not legal; info["action_mask"] (int8, as Gymnasium's
// Discrete.sample(mask) takes it) marks the legal ids. info["legal_obs"] keeps the rows of
// the legal actions alone, in the order of info["legal_actions"], as the learners see them.
//
// Seeds: episode k after reset(seed=s) is seeded with EpisodeSeed(s, k), the same function a
// vector environment uses, so ltt.make(seed=vec.env_seed(i)) plays environment i of a vector
// environment. make's seed (default 1) starts the sequence that reset() without a seed
// continues; nothing depends on the clock.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "ltt/core/error.h"
#include "ltt/registry/registry.h"
#include "ltt/vec/vector_environment.h"

namespace py = pybind11;

namespace ltt::python {
namespace {

class Env {
 public:
  Env(const std::string& domain, const std::optional<std::string>& view,
      std::optional<std::uint64_t> seed, const std::optional<std::string>& state,
      const py::kwargs& params)
      : domain_(DomainOf(domain, params)),
        view_(view ? *view : domain_->default_view()),
        info_(FindViewOrThrow(*domain_, view_)),
        env_(domain_->MakeEnvironment({view_})),
        root_(seed ? *seed : 1) {
    if (info_.sparse) {
      // the shape of a sparse row, from a first observation of an environment of its own
      // (this one's state and seeds stay untouched)
      auto probe = domain_->MakeEnvironment({view_});
      probe->Reset(0);
      probe->Observe(0, obs_);
      active_per_row_ = obs_.active_per_row();
    }
    if (state) LoadState(*state);
  }

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed) {
      root_ = *seed;
      next_episode_ = 0;
    }
    env_->Reset(EpisodeSeed(root_, next_episode_++));
    started_ = true;
    return Current();
  }

  // A state string starts an episode in that state; it counts as the next episode of the
  // seed sequence, whose seed then drives the randomness to come.
  void LoadState(const std::string& text) {
    env_->LoadState(text, EpisodeSeed(root_, next_episode_));
    ++next_episode_;
    started_ = true;
  }

  py::tuple Step(const py::object& given) {
    if (!started_) throw Error("step before the first reset(): call reset()");
    if (env_->terminal()) throw Error("the episode is over: call reset()");
    Observe();
    // an action id is an int (or a numpy integer): True is no action 1, and 2**31 is an
    // illegal action like any other, not a TypeError
    const std::string legal = "legal here: " + LegalList();
    if (py::isinstance<py::bool_>(given))
      throw Error("action " + py::repr(given).cast<std::string>() + ": a bool, not an action id (" +
                  legal + ")");
    PyObject* index = PyNumber_Index(given.ptr());
    if (!index) {
      PyErr_Clear();
      throw Error("action " + Shorten(py::repr(given).cast<std::string>()) +
                  ": expected an integer action id (" + legal + ")");
    }
    int overflow = 0;
    const long long id = PyLong_AsLongLongAndOverflow(index, &overflow);
    Py_DECREF(index);
    PyErr_Clear();
    if (overflow != 0 || id < 0 || id >= kMaxActions)
      throw Error("action " + Shorten(py::repr(given).cast<std::string>()) +
                  " is not legal here (" + "legal: " + LegalList() + ")");
    const int action = static_cast<int>(id);
    if (obs_.IndexOf(action) < 0)
      throw Error("action " + std::to_string(action) + " is not legal here (legal: " + LegalList() +
                  ")");
    const double reward = env_->Step(action);
    const bool over = env_->terminal();
    const bool truncated = over && env_->truncated();
    py::array_t<float> obs = Obs();
    return py::make_tuple(obs, reward, over && !truncated, truncated, Info(obs));
  }

  py::tuple Current() {
    py::array_t<float> obs = Obs();  // observes the state Info() then reads
    return py::make_tuple(obs, Info(obs));
  }

  const Domain& domain() const { return *domain_; }
  const std::string& view() const { return view_; }
  const ViewInfo& info() const { return info_; }
  Environment& env() { return *env_; }
  bool started() const { return started_; }
  int active_per_row() const { return active_per_row_; }

  std::vector<std::string> FeatureNames() const {
    std::vector<std::string> names;
    for (int i = 0; i < info_.features; ++i) names.push_back(env_->FeatureName(0, i));
    return names;
  }

 private:
  void Observe() { env_->Observe(0, obs_); }

  std::string LegalList() const {
    std::string out;
    for (int i = 0; i < obs_.num_actions(); ++i)
      out += (out.empty() ? "" : ", ") + std::to_string(obs_.action(i));
    return out;
  }

  // (kMaxActions, features) float32, row a the features of action id a (a sparse view's
  // one-hot), zero rows for the ids that are not legal: make_vec's layout
  py::array_t<float> Obs() {
    Observe();
    const auto cols = static_cast<py::ssize_t>(info_.features);
    py::array_t<float> out({static_cast<py::ssize_t>(kMaxActions), cols});
    float* data = out.mutable_data();
    std::memset(data, 0, sizeof(float) * static_cast<std::size_t>(kMaxActions * cols));
    for (int r = 0; r < obs_.num_actions(); ++r) {
      float* row = data + static_cast<std::size_t>(obs_.action(r)) * static_cast<std::size_t>(cols);
      if (obs_.sparse()) {
        for (int index : obs_.active(r)) row[index] = 1.0f;
      } else {
        const std::span<const double> values = obs_.features(r);
        for (std::size_t f = 0; f < values.size(); ++f) row[f] = static_cast<float>(values[f]);
      }
    }
    return out;
  }

  py::dict Info(const py::array_t<float>& obs) {
    // Obs() has just observed the current state and written `obs` from it
    py::dict info;
    const auto cols = static_cast<std::size_t>(info_.features);
    const auto legal_count = static_cast<py::ssize_t>(obs_.num_actions());
    std::vector<int> legal;
    py::array_t<std::int8_t> mask(kMaxActions);
    std::int8_t* m = mask.mutable_data();
    std::fill(m, m + kMaxActions, std::int8_t{0});
    py::array_t<float> legal_obs({legal_count, static_cast<py::ssize_t>(cols)});
    float* rows = legal_obs.mutable_data();
    for (int i = 0; i < obs_.num_actions(); ++i) {
      const int a = obs_.action(i);
      legal.push_back(a);
      m[a] = 1;
      std::memcpy(rows + static_cast<std::size_t>(i) * cols,
                  obs.data() + static_cast<std::size_t>(a) * cols, sizeof(float) * cols);
    }
    info["legal_actions"] = legal;
    info["action_mask"] = mask;
    info["legal_obs"] = legal_obs;
    info["score"] = env_->episode_return();
    info["steps"] = env_->episode_steps();
    if (obs_.sparse()) {
      // the indices of the ones, (kMaxActions, ones per row), -1 in rows not legal
      const int k = active_per_row_;
      py::array_t<std::int32_t> active(
          {static_cast<py::ssize_t>(kMaxActions), static_cast<py::ssize_t>(k)});
      std::int32_t* a = active.mutable_data();
      std::fill(a, a + kMaxActions * k, -1);
      for (int r = 0; r < obs_.num_actions(); ++r) {
        std::int32_t* row = a + static_cast<std::ptrdiff_t>(obs_.action(r)) * k;
        for (int index : obs_.active(r)) *row++ = index;
      }
      info["active"] = active;
    }
    return info;
  }

  std::shared_ptr<const Domain> domain_;
  std::string view_;
  ViewInfo info_;
  std::unique_ptr<Environment> env_;
  Observation obs_;
  std::uint64_t root_;
  std::uint64_t next_episode_ = 0;
  bool started_ = false;
  int active_per_row_ = 0;
};

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<Env>(m, "_Env",
                  "The C++ core of ltt.Env (one environment of a registered domain); use "
                  "ltt.make, which wraps it as a Gymnasium environment.")
      .def("reset", &Env::Reset, py::arg("seed") = py::none(),
           "Starts an episode -> (obs, info). With a seed, episode 0 of that seed's sequence; "
           "without, the next episode of the current sequence.")
      .def("step", &Env::Step, py::arg("action"),
           "Takes the action with this id -> (obs, reward, terminated, truncated, info).")
      .def("observe", &Env::Current, "The current (obs, info) without stepping.")
      .def(
          "state_string", [](Env& e) { return e.env().SaveState(); },
          "The current state as one line that ltt.make(..., state=S) or load_state restores.")
      .def("load_state", &Env::LoadState, py::arg("state"),
           "Starts an episode in the state of a state string (the next episode's seed drives "
           "what follows).")
      .def(
          "describe", [](Env& e) { return e.env().DescribeState(); },
          "The current state in words (empty where the domain does not say).")
      .def_property_readonly(
          "action_space_n", [](const Env&) { return kMaxActions; },
          "The number of action ids, the most actions any state of any domain has (4).")
      .def_property_readonly(
          "num_features", [](const Env& e) { return e.info().features; },
          "The size of one feature row.")
      .def_property_readonly("feature_names", &Env::FeatureNames,
                             "The features' names (f0, f1, ... where the domain has none).")
      .def_property_readonly(
          "sparse", [](const Env& e) { return e.info().sparse; },
          "True for a binary sparse view (one-hot rows, info['active'] their indices).")
      .def_property_readonly("active_per_row", &Env::active_per_row,
                             "The ones in each legal row of a sparse view (0 for a dense view).")
      .def_property_readonly(
          "domain", [](const Env& e) { return e.domain().name(); }, "The domain's name.")
      .def_property_readonly(
          "view", [](const Env& e) { return e.view(); }, "The feature view's name.")
      .def_property_readonly(
          "episode_limit", [](const Env& e) { return e.domain().episode_limit(); },
          "The decisions after which an episode is truncated.");
  m.def(
      "_make",
      [](const std::string& domain, const std::optional<std::string>& features,
         std::optional<std::uint64_t> seed, const std::optional<std::string>& state,
         const py::kwargs& params) {
        return std::make_unique<Env>(domain, features, seed, state, params);
      },
      py::arg("domain"), py::arg("features") = py::none(), py::arg("seed") = py::none(),
      py::arg("state") = py::none(), "The C++ core of ltt.make (which takes the same arguments).");
}

}  // namespace ltt::python
