"""Builds ltt's compiled module with the project's CMake for `pip install .` (see
pyproject.toml, which holds the package's metadata).

The module is configured in a build folder of its own (build-pip/ beside this file, or
LTT_CMAKE_BUILD_DIR) without the tests, and only the `_ltt` target and the libraries it links
are built. CMAKE_ARGS adds CMake arguments (for example -DCMAKE_CXX_COMPILER_LAUNCHER=ccache);
CMAKE_BUILD_PARALLEL_LEVEL sets the build jobs (default 2).
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def cmake_version():
    """The version in CMakeLists.txt's project() call, the one version of the project."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(ltt VERSION ([0-9][0-9.]*)", text).group(1)


class CMakeExtension(Extension):
    """An extension module that CMake builds (setuptools compiles no sources of it)."""

    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures the project with CMake, builds the `_ltt` target, copies the module."""

    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("LTT_CMAKE_BUILD_DIR")
                                 or ROOT / "build-pip" / "cmake").resolve()
        build_dir.mkdir(parents=True, exist_ok=True)
        configure = ["cmake", "-S", str(ROOT), "-B", str(build_dir),
                     "-DCMAKE_BUILD_TYPE=Release", "-DLTT_BUILD_TESTS=OFF",
                     "-DLTT_BUILD_PYTHON=ON", "-DLTT_WITH_MPI=OFF",
                     f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja") and not (build_dir / "CMakeCache.txt").exists():
            configure += ["-G", "Ninja"]
        configure += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_ltt", "-j", jobs],
                       check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = build_dir / "python" / "ltt" / f"_ltt{suffix}"
        if not built.exists():
            raise RuntimeError(f"CMake built no {built.name} in {built.parent}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(
    version=cmake_version(),
    ext_modules=[CMakeExtension("ltt._ltt")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-pip"}},
    zip_safe=False,
)
