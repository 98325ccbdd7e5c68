// Placeholder: filled in by the binding work of this part.
#include "bindings.h"

namespace ltt::python {

void BindVecEnv(pybind11::module_& /*m*/) {}

}  // namespace ltt::python
