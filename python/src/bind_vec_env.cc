// ltt.make_vec: n environments stepped together in C++ (ltt::VectorEnvironment), the GIL
// released while they step. Every output is a numpy array over the C++ buffer it is written
// into, made once: step() copies nothing and allocates only its result tuple, and each
// array is valid until the next step() or reset() (read-only; .copy() one to keep it).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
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

class VecEnv {
 public:
  VecEnv(const std::string& domain, int n, int threads, std::uint64_t seed,
         const std::optional<std::string>& view, const py::kwargs& params) {
    auto d = DomainOf(domain, params);
    const std::string v = view ? *view : d->default_view();
    core_ = std::make_shared<VectorEnvironment>(d, v, n, threads, seed);
    seed_ = seed;
    // the arrays keep the buffers alive through a capsule holding the core
    owner_ = py::capsule(new std::shared_ptr<VectorEnvironment>(core_), [](void* p) {
      delete static_cast<std::shared_ptr<VectorEnvironment>*>(p);
    });
    const auto N = static_cast<py::ssize_t>(n);
    const auto A = static_cast<py::ssize_t>(kMaxActions);
    const auto F = static_cast<py::ssize_t>(core_->num_features());
    VectorEnvironment& c = *core_;
    obs_ = View<float>(c.obs().data(), {N, A, F});
    reward_ = View<double>(c.reward().data(), {N});
    terminated_ = View<bool>(c.terminated().data(), {N});
    truncated_ = View<bool>(c.truncated().data(), {N});
    info_["action_mask"] = View<bool>(c.mask().data(), {N, A});
    info_["score"] = View<double>(c.score().data(), {N});
    info_["steps"] = View<std::int32_t>(c.steps().data(), {N});
    info_["episode"] = View<std::int64_t>(c.episode().data(), {N});
    if (c.sparse())
      info_["active"] = View<std::int32_t>(c.active().data(),
                                           {N, A, static_cast<py::ssize_t>(c.active_per_row())});
  }

  py::tuple Reset() {
    {
      py::gil_scoped_release unlocked;
      core_->Reset();
    }
    return py::make_tuple(obs_, info_);
  }

  py::tuple Step(const py::object& given_ids) {
    // any sequence of ids (a list, an array), but integers: a float array would be
    // truncated to ids without a word
    const py::array given = py::array::ensure(given_ids);
    if (!given) throw Error("step: actions: expected an integer array, one id per environment");
    const char kind = given.dtype().kind();
    if (kind != 'i' && kind != 'u')
      throw Error("step: actions of dtype " + py::str(given.dtype()).cast<std::string>() +
                  ": expected integer action ids");
    const auto actions =
        py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(given);
    if (actions.ndim() != 1 || actions.shape(0) != core_->size())
      throw Error("step: actions of shape " + Shape(actions) + ": expected (" +
                  std::to_string(core_->size()) + ",), one action id per environment");
    const std::span<const std::int64_t> ids(actions.data(),
                                            static_cast<std::size_t>(actions.shape(0)));
    {
      py::gil_scoped_release unlocked;
      core_->Step(ids);
    }
    return py::make_tuple(obs_, reward_, terminated_, truncated_, info_);
  }

  VectorEnvironment& core() { return *core_; }
  std::uint64_t seed() const { return seed_; }

 private:
  template <typename T, typename U>
  py::array View(U* data, std::vector<py::ssize_t> shape) {
    py::array out(py::dtype::of<T>(), shape, {}, static_cast<const void*>(data), owner_);
    out.attr("flags").attr("writeable") = false;
    return out;
  }

  static std::string Shape(const py::array& a) {
    std::string out = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      out += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
    return out + ")";
  }

  std::shared_ptr<VectorEnvironment> core_;
  std::uint64_t seed_ = 1;
  py::capsule owner_;
  py::array obs_, reward_, terminated_, truncated_;
  py::dict info_;
};

}  // namespace

void BindVecEnv(py::module_& m) {
  py::class_<VecEnv>(m, "VecEnv",
                     "n environments stepped together in C++ on a fixed pool of threads (see "
                     "ltt.make_vec).")
      .def("reset", &VecEnv::Reset,
           "Every environment starts its episode 0 -> (obs, info), arrays valid until the "
           "next step or reset.")
      .def("step", &VecEnv::Step, py::arg("actions"),
           "One action id per environment -> (obs, reward, terminated, truncated, info): "
           "read-only views of the C++ buffers, valid until the next step (.copy() to keep). "
           "An environment whose episode ended on the last step ignores its action and "
           "starts its next episode.")
      .def(
          "env_seed", [](const VecEnv& v, std::uint64_t i) { return EnvSeed(v.seed(), i); },
          py::arg("index"),
          "The seed with which ltt.make(seed=...) plays environment i's episodes.")
      .def_property_readonly(
          "num_envs", [](VecEnv& v) { return v.core().size(); }, "n, the environments stepped.")
      .def_property_readonly(
          "threads", [](VecEnv& v) { return v.core().threads(); },
          "The threads that step them (the caller's one among them).")
      .def_property_readonly(
          "action_space_n", [](const VecEnv&) { return kMaxActions; },
          "The number of action ids, the most actions any state of any domain has (4).")
      .def_property_readonly(
          "num_features", [](VecEnv& v) { return v.core().num_features(); },
          "The size of one feature row.")
      .def_property_readonly(
          "sparse", [](VecEnv& v) { return v.core().sparse(); },
          "True for a binary sparse view (one-hot rows, info['active'] their indices).")
      .def_property_readonly(
          "domain", [](VecEnv& v) { return v.core().domain().name(); }, "The domain's name.")
      .def_property_readonly(
          "view", [](VecEnv& v) { return v.core().view(); }, "The feature view's name.")
      .def_property_readonly(
          "episode_limit", [](VecEnv& v) { return v.core().domain().episode_limit(); },
          "The decisions after which an episode is truncated.");
  m.def(
      "make_vec",
      [](const std::string& domain, const py::object& n, const py::object& threads,
         std::uint64_t seed, const std::optional<std::string>& features, const py::kwargs& params) {
        const auto size =
            static_cast<int>(WholeArg(n, "make_vec: n", 1, kMaxVectorEnvironments,
                                      "the most environments one vector environment holds"));
        const auto workers = static_cast<int>(
            WholeArg(threads, "make_vec: threads", 1, std::min(size, kMaxVectorThreads),
                     "at most one thread per environment, and " +
                         std::to_string(kMaxVectorThreads) + " in all"));
        return std::make_unique<VecEnv>(domain, size, workers, seed, features, params);
      },
      py::arg("domain"), py::arg("n") = 64, py::arg("threads") = 1, py::arg("seed") = 1,
      py::arg("features") = py::none(),
      "n environments of a registered domain stepped together on `threads` threads; "
      "environment i's episodes are seeded from (seed, i, episode) only, so any thread count "
      "gives the same results.");
  m.def(
      "bench_vec_cpp",
      [](const std::string& domain, const py::object& n, const py::object& threads, double seconds,
         const std::optional<std::string>& features, std::uint64_t seed) {
        const auto size =
            static_cast<int>(WholeArg(n, "bench_vec_cpp: n", 1, kMaxVectorEnvironments,
                                      "the most environments one vector environment holds"));
        const auto workers = static_cast<int>(WholeArg(threads, "bench_vec_cpp: threads", 1,
                                                       std::min(size, kMaxVectorThreads),
                                                       "at most one thread per environment"));
        if (!(seconds >= 0.01 && seconds <= 3600))
          throw Error("bench_vec_cpp: seconds = " + std::to_string(seconds) +
                      ": expected 0.01..3600");
        auto d = MakeDomain(domain);
        VectorEnvironment vec(d, features ? *features : d->default_view(), size, workers, seed);
        Rng rng(seed);
        py::gil_scoped_release unlocked;
        return RandomPolicyStepsPerSecond(vec, rng, seconds);
      },
      py::arg("domain"), py::arg("n"), py::arg("threads"), py::arg("seconds"),
      py::arg("features") = py::none(), py::arg("seed") = 1,
      "Steps per second of the vector environment under uniformly random legal actions drawn "
      "in C++: the loop of `ltt bench vec-random`, for comparing with the same loop in "
      "Python.");
}

}  // namespace ltt::python
