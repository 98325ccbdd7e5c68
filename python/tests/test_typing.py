"""The package ships type information and documents itself: the stub of the compiled module
(_ltt.pyi) names exactly what the module has, with the same parameters; the Python modules are
annotated; py.typed marks the package as typed; every public function, class, method and
property has a docstring."""

import ast
import inspect
import pathlib
import re

import pytest

import ltt
from ltt import _ltt

PACKAGE = pathlib.Path(ltt.__file__).parent
STUB = PACKAGE / "_ltt.pyi"
PYTHON_MODULES = [ltt._env, ltt.spaces, ltt._trial, ltt._store]
# methods a subclass overrides: in the stub for type checkers, defined by no base at run time
HOOKS = {("Student", "start_episode"), ("Student", "step"), ("Teacher", "should_advise")}


def test_the_package_ships_its_stub_and_py_typed():
    assert (PACKAGE / "py.typed").is_file()
    assert STUB.is_file()
    compile(STUB.read_text(), str(STUB), "exec")


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_members(node):
    names = {}
    for item in node.body:
        if isinstance(item, (ast.FunctionDef, ast.ClassDef)):
            names[item.name] = item
        elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
            names[item.target.id] = item
    return names


def test_the_stub_names_what_the_compiled_module_has():
    stub = stub_members(stub_tree())
    runtime = {n for n in dir(_ltt) if not n.startswith("__")} | {"__version__"}
    assert set(stub) == runtime
    for name, node in stub.items():
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(_ltt, name)
        have = {n for n in vars(cls) if not n.startswith("_")}
        declared = {n for n in stub_members(node) if not n.startswith("_")}
        hooks = {m for c, m in HOOKS if c == name}
        assert declared - hooks == have, name


def split_top_level(text):
    """Splits a parameter list at the commas outside brackets."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def runtime_params(function):
    """The parameter names in pybind11's signature line (None when overloaded)."""
    doc = function.__doc__ or ""
    if "Overloaded function." in doc:
        return None
    match = re.match(r"\w+\((.*)\) ->", doc.split("\n")[0])
    names = []
    for part in split_top_level(match.group(1)):
        name = re.split(r"[:=]", part)[0].strip()
        names.append("**" if name.startswith("**") else name)
    return [n for n in names if n != "self"]


def stub_params(node):
    a = node.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
    if a.vararg:
        names.append("*" + a.vararg.arg)
    if a.kwarg:
        names.append("**")
    return [n for n in names if n != "self"]


def test_the_stubs_parameters_are_the_modules():
    checked = 0
    for name, node in stub_members(stub_tree()).items():
        if isinstance(node, ast.FunctionDef):
            pairs = [(getattr(_ltt, name), node)]
        elif isinstance(node, ast.ClassDef):
            cls = getattr(_ltt, name)
            pairs = [(vars(cls)[m], n) for m, n in stub_members(node).items()
                     if isinstance(n, ast.FunctionDef) and m in vars(cls)
                     and not isinstance(vars(cls)[m], property)]
        else:
            continue
        for function, stub_node in pairs:
            expected = runtime_params(function)
            if expected is None:
                continue
            assert stub_params(stub_node) == expected, f"{name}.{stub_node.name}"
            checked += 1
    assert checked > 20


@pytest.mark.parametrize("module", PYTHON_MODULES, ids=lambda m: m.__name__)
def test_the_python_modules_are_annotated(module):
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        functions = [obj] if inspect.isfunction(obj) else []
        if inspect.isclass(obj):
            for member_name, member in vars(obj).items():
                if isinstance(member, property):
                    member = member.fget
                if inspect.isfunction(member) and (not member_name.startswith("_")
                                                   or member_name == "__init__"):
                    functions.append(member)
        for function in functions:
            signature = inspect.signature(function)
            for p in list(signature.parameters.values())[1 if "." in function.__qualname__ else 0:]:
                assert p.annotation is not inspect.Parameter.empty, f"{function.__qualname__}: {p}"
            assert "return" in function.__annotations__, function.__qualname__


def documented(obj):
    """Whether obj has a docstring of its own beyond pybind11's signature lines."""
    doc = obj.__doc__ or ""
    text = [line for line in doc.splitlines()
            if line.strip() and not re.match(r"^(\d+\. )?[\w.]+\(.*\) -> ", line)]
    return bool(text)


def public_api():
    """Every public function, class, method and property of the package."""
    found = []
    for name in dir(ltt):
        if name.startswith("_"):
            continue
        obj = getattr(ltt, name)
        if inspect.ismodule(obj):
            members = [(f"{name}.{n}", getattr(obj, n)) for n in getattr(obj, "__all__", [])]
        else:
            members = [(name, obj)]
        for label, member in members:
            if not (callable(member) or inspect.isclass(member)):
                continue
            found.append((label, member))
            if inspect.isclass(member):
                for attr, value in vars(member).items():
                    if attr.startswith("_") and attr != "__init__":
                        continue
                    if attr == "__init__" and inspect.isfunction(value):
                        continue  # a Python class's docstring says what its constructor takes
                    if callable(value) or isinstance(value, property):
                        found.append((f"{label}.{attr}", value))
    return found


def test_every_public_function_class_method_and_property_has_a_docstring():
    api = public_api()
    assert len(api) > 100
    missing = [label for label, obj in api if not documented(obj)]
    assert not missing, missing
