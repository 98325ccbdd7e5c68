"""`pip install .`: the metadata agrees with the build, and (with LTT_TEST_WHEEL=1, as it
takes minutes) pip builds a wheel through the project's CMake that installs and imports."""

import os
import pathlib
import shutil
import subprocess
import sys
import tomllib
import zipfile

import pytest

import ltt

SOURCE = pathlib.Path(os.environ["LTT_SOURCE_DIR"])


def test_pyproject_builds_the_package_from_python_ltt_with_its_type_files():
    project = tomllib.loads((SOURCE / "pyproject.toml").read_text())
    assert project["build-system"]["build-backend"] == "setuptools.build_meta"
    assert project["project"]["name"] == "ltt" and "version" in project["project"]["dynamic"]
    assert project["tool"]["setuptools"]["package-dir"] == {"ltt": "python/ltt"}
    assert set(project["tool"]["setuptools"]["package-data"]["ltt"]) == {"py.typed", "*.pyi"}
    # the one version: CMakeLists.txt's, which the module reports and setup.py reads
    assert f"project(ltt VERSION {ltt.__version__}" in (SOURCE / "CMakeLists.txt").read_text()


def test_the_build_folder_package_has_the_same_files_as_the_source():
    built = pathlib.Path(ltt.__file__).parent
    source = SOURCE / "python" / "ltt"
    shipped = {p.name for p in source.iterdir() if p.suffix in (".py", ".pyi", ".typed")}
    assert shipped <= {p.name for p in built.iterdir()}


@pytest.mark.skipif(not os.environ.get("LTT_TEST_WHEEL"),
                    reason="set LTT_TEST_WHEEL=1 to build a wheel with pip (minutes)")
def test_pip_builds_a_wheel_that_installs_and_imports(tmp_path):
    env = dict(os.environ)
    # a CMake build folder given by the caller is reused (then a rerun is quick)
    env.setdefault("LTT_CMAKE_BUILD_DIR", str(tmp_path / "cmake"))
    if shutil.which("ccache") and "CMAKE_ARGS" not in env:
        env["CMAKE_ARGS"] = "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
    env.pop("PYTHONPATH", None)
    wheels = tmp_path / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-build-isolation", "--no-deps",
                    "--no-index", "-w", str(wheels), str(SOURCE)], env=env, check=True,
                   cwd=tmp_path)
    (wheel,) = wheels.glob("ltt-*.whl")
    assert wheel.name.startswith(f"ltt-{ltt.__version__}-")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        archive.extractall(site)
    for name in ("ltt/__init__.py", "ltt/_env.py", "ltt/spaces.py", "ltt/py.typed",
                 "ltt/_ltt.pyi"):
        assert name in names
    assert any(n.startswith("ltt/_ltt.") and n.endswith(".so") for n in names)
    assert not any(n.startswith("tests/") or "/tests/" in n for n in names)
    check = ("import ltt, pathlib, sys; "
             "assert pathlib.Path(ltt.__file__).parent == pathlib.Path(sys.argv[1]) / 'ltt'; "
             "print(ltt.__version__, ltt.make('pacman', seed=1).reset()[0].shape)")
    out = subprocess.run([sys.executable, "-c", check, str(site)], env=dict(env, PYTHONPATH=str(site)),
                         cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.split() == [ltt.__version__, "(4,", "7)"]
