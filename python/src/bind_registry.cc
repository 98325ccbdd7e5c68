// The registry from Python: the names of domains, learners and teachers and what each takes,
// read from the same table the command line and the experiment files use.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.h"
#include "ltt/core/error.h"
#include "ltt/registry/registry.h"

namespace py = pybind11;

namespace ltt::python {
namespace {

py::dict DescribeSchema(const ParamSchema& schema) {
  py::dict out;
  for (const ParamSpec& spec : schema) {
    py::dict p;
    switch (spec.kind) {
      case ParamSpec::Kind::kNumber:
      case ParamSpec::Kind::kWhole:
        p["kind"] = spec.kind == ParamSpec::Kind::kWhole ? "whole" : "number";
        p["default"] = spec.fallback;
        p["range"] = py::make_tuple(spec.lo, spec.hi);
        break;
      case ParamSpec::Kind::kText:
        p["kind"] = "text";
        p["default"] = spec.text_fallback;
        p["choices"] = spec.choices;
        break;
    }
    p["meaning"] = spec.meaning;
    out[py::str(spec.key)] = p;
  }
  return out;
}

}  // namespace

long long WholeArg(const py::handle& value, const std::string& what, long long lo, long long hi,
                   const std::string& why) {
  const std::string expected = ": expected a whole number in " + std::to_string(lo) + ".." +
                               std::to_string(hi) + (why.empty() ? "" : " (" + why + ")");
  const std::string shown = Shorten(py::repr(value).cast<std::string>());
  if (py::isinstance<py::bool_>(value))
    throw Error(what + " = " + shown + ": a bool, not a number" + expected);
  PyObject* index = PyNumber_Index(value.ptr());
  if (!index) {
    PyErr_Clear();
    throw Error(what + " = " + shown + expected);
  }
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index, &overflow);
  Py_DECREF(index);
  if (overflow != 0 || (v == -1 && PyErr_Occurred()) || v < lo || v > hi) {
    PyErr_Clear();
    throw Error(what + " = " + shown + expected);
  }
  return v;
}

std::shared_ptr<const Domain> DomainOf(const std::string& name, const py::kwargs& params) {
  std::string spec = name;
  char sep = name.find(':') == std::string::npos ? ':' : ',';
  for (const auto& [key, value] : params) {
    spec += sep + py::str(key).cast<std::string>() + "=" + py::str(value).cast<std::string>();
    sep = ',';
  }
  return MakeDomain(spec);
}

void BindRegistry(py::module_& m) {
  m.def("domains", &DomainNames, "The registered domains' names.");
  m.def("learners", &LearnerNames, "The registered learning algorithms' names.");
  m.def("teachers", &TeacherNames, "The registered teachers' names.");
  m.def("describe", &DescribeRegistry,
        "Everything registered, with parameters and defaults (what `ltt list` prints).");
  m.def(
      "domain_info",
      [](const std::string& spec) {
        const auto domain = MakeDomain(spec);
        py::dict out;
        out["name"] = domain->name();
        out["default_view"] = domain->default_view();
        out["episode_limit"] = domain->episode_limit();
        py::dict views;
        for (const ViewInfo& v : domain->views()) {
          py::dict view;
          view["features"] = v.features;
          view["sparse"] = v.sparse;
          view["summary"] = v.summary;
          views[py::str(v.name)] = view;
        }
        out["views"] = views;
        const auto name_end = spec.find(':');
        out["params"] = DescribeSchema(FindDomainEntry(spec.substr(0, name_end), "domain").params);
        return out;
      },
      py::arg("domain"),
      "A domain's views (features, sparse), episode limit and parameters; DOMAIN may carry "
      "parameters (\"gridworld:slip=0.1\").");
  m.def(
      "teacher_info",
      [](const std::string& name) {
        const TeacherEntry& entry = FindTeacherEntry(name, "teacher");
        py::dict out;
        out["name"] = entry.name;
        out["summary"] = entry.summary;
        out["needs_intention"] = entry.needs_intention;
        out["learned"] = entry.learned;
        out["dense_acting"] = entry.dense_acting;
        out["params"] = DescribeSchema(entry.params);
        return out;
      },
      py::arg("name"), "A teacher's parameters and what it needs from a trial.");
}

}  // namespace ltt::python
