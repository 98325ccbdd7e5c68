cmake_minimum_required(VERSION 3.25)
project(ltt VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "ltt refuses in-source builds: configure with -B build")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LTT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LTT_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
set(LTT_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
# Each target's sources compiled in batches, one translation unit a batch: the heavy headers
# (CLI11, nlohmann-json, GoogleTest, toml++) are parsed and their templates instantiated
# once a batch instead of once a file, which is most of a cold build's time. The machine code
# of each function is the same either way (no flag changes). scripts/tidy.sh turns it off, so
# that every file is still checked on its own.
option(LTT_UNITY_BUILD "Compile each target's sources in batches of 8" ON)
if(LTT_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

include(cmake/LttTargets.cmake)
include(GNUInstallDirs)

# `import ltt`: the Python module, built with Debian's pybind11 for Debian's /usr/bin/python3
# when both are present. Not in sanitizer builds: a sanitized module cannot load into a plain
# interpreter. The module links the same static libraries as ltt, so they are then compiled
# position-independent.
set(LTT_PYTHON_DEFAULT OFF)
if(NOT LTT_SANITIZE AND NOT LTT_FUZZ AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the ltt module is built for")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(LTT_PYTHON_DEFAULT ON)
  endif()
endif()
option(LTT_BUILD_PYTHON "Build the Python module (import ltt; needs pybind11-dev)" ${LTT_PYTHON_DEFAULT})
if(LTT_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "LTT_BUILD_PYTHON is ON but pybind11 was not found (Debian: pybind11-dev)")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# The reference recordings ship in tests/data/reference, so every clone checks fidelity.
# The reference framework's own files (its maze file) are not ours to ship: the one test
# that reads them skips when this folder is absent.
set(LTT_FRAMEWORK_DIR "${CMAKE_SOURCE_DIR}/../shared/reference/ms-pacman-vs-ghosts" CACHE PATH
    "Folder of the reference framework's own files (optional: the maze comparison skips without it)")

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# the commit the binary was built from, recorded in every results store
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE LTT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT LTT_GIT_COMMIT)
  set(LTT_GIT_COMMIT "unknown")
endif()

# The domains ltt is built with. Each is a folder of src/ltt/domains/ whose CMakeLists.txt
# calls ltt_domain() (cmake/LttTargets.cmake): its library, its registry entry and its tests.
# Adding a domain is its folder plus its name here.
set(LTT_DOMAINS pacman mountain_car gridworld)

# `ltt play` (the browser hint system) needs cpp-httplib; without it ltt has no play command.
option(LTT_BUILD_PLAY "Build ltt play, the browser hint system (needs libcpp-httplib-dev)" ON)

# the library layers, from the bottom: each may include only the ones above it in this list
add_subdirectory(src/ltt/core)
add_subdirectory(src/ltt/store)
add_subdirectory(src/ltt/stats)
add_subdirectory(src/ltt/analysis)
add_subdirectory(src/ltt/learn)
add_subdirectory(src/ltt/teach)
foreach(domain IN LISTS LTT_DOMAINS)
  add_subdirectory(src/ltt/domains/${domain})
endforeach()
add_subdirectory(src/ltt/registry)
add_subdirectory(src/ltt/vec)
add_subdirectory(src/ltt/run)
# the applications: libraries of one program each, then the programs
add_subdirectory(apps/report)
add_subdirectory(apps/advice_map_study)
if(LTT_BUILD_PLAY)
  add_subdirectory(apps/play)
endif()
add_subdirectory(apps/ltt)
if(LTT_FUZZ)
  add_subdirectory(fuzz)
endif()

# ltt-mpi, the MPI driver for clusters, is built when MPI is found; ltt itself never needs MPI.
find_package(MPI COMPONENTS CXX QUIET)
option(LTT_WITH_MPI "Build ltt-mpi, the MPI experiment driver" ${MPI_CXX_FOUND})
if(LTT_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "LTT_WITH_MPI is ON but no MPI for C++ was found (Debian: libopenmpi-dev)")
  endif()
  add_subdirectory(apps/ltt-mpi)
endif()

if(LTT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

# after enable_testing(), so that its pytest files become ctest tests
if(LTT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(LTT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
