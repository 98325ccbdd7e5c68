// Placeholder: filled in by the binding work of this part.
#include "bindings.h"

namespace ltt::python {

void BindStore(pybind11::module_& /*m*/) {}

}  // namespace ltt::python
