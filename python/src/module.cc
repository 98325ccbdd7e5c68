// ltt._ltt, the compiled core of `import ltt`. An ltt::Error reaching Python becomes a
// ValueError carrying the same one-line message the command line prints.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "ltt/core/error.h"

PYBIND11_MODULE(_ltt, m) {
  m.doc() = "ltt: reinforcement-learning teachers that advise students under a budget";
  m.attr("__version__") = LTT_VERSION;
  pybind11::register_exception<ltt::Error>(m, "LttError", PyExc_ValueError).attr("__doc__") =
      "An error of ltt's C++ core: a ValueError with the CLI's one-line message.";
  ltt::python::BindRegistry(m);
  ltt::python::BindEnv(m);
  ltt::python::BindVecEnv(m);
  ltt::python::BindLearning(m);
  ltt::python::BindStore(m);
}
