// The parts of the ltt Python module, one binding function per file, called in order by
// module.cc: the registry first, because the others name domains, learners and teachers by
// its names.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "ltt/learn/domain.h"

namespace ltt::python {

// A domain from its name and keyword parameters: ("gridworld", slip=0.1) is the registry's
// "gridworld:slip=0.1", checked there, so errors read as on the command line.
std::shared_ptr<const Domain> DomainOf(const std::string& name, const pybind11::kwargs& params);

// A whole number a user passed (a size, a count, an action id) in lo..hi: a Python int or
// anything with __index__ (a numpy integer), never a bool or a float. Otherwise throws
// ltt::Error (ValueError) "WHAT = VALUE: expected a whole number in lo..hi" and `why`, so
// that 10**9 or 2**70 is an error that names the limit, not a TypeError or an allocation.
long long WholeArg(const pybind11::handle& value, const std::string& what, long long lo,
                   long long hi, const std::string& why = "");

void BindRegistry(pybind11::module_& m);  // domains, learners, teachers, their parameters
void BindEnv(pybind11::module_& m);       // ltt.make: one Gymnasium-shaped environment
void BindVecEnv(pybind11::module_& m);    // ltt.make_vec: batched environments on threads
void BindLearning(pybind11::module_& m);  // Learner, Teacher, Student, run_trial
void BindStore(pybind11::module_& m);     // load_store: a results store as arrays

}  // namespace ltt::python
