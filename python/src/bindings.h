// The parts of the ltt Python module, one binding function per file, called in order by
// module.cc: the registry first, because the others name domains, learners and teachers by
// its names.
#pragma once

#include <pybind11/pybind11.h>

namespace ltt::python {

void BindRegistry(pybind11::module_& m);  // domains, learners, teachers, their parameters
void BindEnv(pybind11::module_& m);       // ltt.make: one Gymnasium-shaped environment
void BindVecEnv(pybind11::module_& m);    // ltt.make_vec: batched environments on threads
void BindLearning(pybind11::module_& m);  // Learner, Teacher, Student, run_trial
void BindStore(pybind11::module_& m);     // load_store: a results store as arrays

}  // namespace ltt::python
