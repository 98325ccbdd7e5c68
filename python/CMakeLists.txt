# import ltt: the compiled core (ltt._ltt) and the Python package around it, assembled in
# BUILD/python/ltt so that PYTHONPATH=BUILD/python finds it; `cmake --install` puts the same
# package in PREFIX/lib/python3.X/dist-packages.
set(LTT_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ltt)

pybind11_add_module(_ltt
  src/module.cc
  src/bind_registry.cc
  src/bind_env.cc
  src/bind_vec_env.cc
  src/bind_learning.cc
  src/bind_store.cc)
target_link_libraries(_ltt PRIVATE ltt_registry ltt_run ltt_store ltt_core fmt::fmt)
target_link_libraries(_ltt PRIVATE ltt_vec)
ltt_configure_target(_ltt)
set_target_properties(_ltt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LTT_PYTHON_PACKAGE_DIR})
target_compile_definitions(_ltt PRIVATE LTT_VERSION="${PROJECT_VERSION}")

# the pure-Python files of the package, its type stubs (.pyi) and its py.typed marker,
# copied beside the module at build time
file(GLOB LTT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ltt/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/ltt/*.pyi)
list(APPEND LTT_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ltt/py.typed)
set(LTT_PYTHON_COPIES)
foreach(source ${LTT_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${LTT_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}
                             ${LTT_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${source})
  list(APPEND LTT_PYTHON_COPIES ${LTT_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(ltt_python_package ALL DEPENDS ${LTT_PYTHON_COPIES})
add_dependencies(_ltt ltt_python_package)

# where Debian's Python looks for packages under a prefix (for /usr/local it searches
# /usr/local/lib/python3.X/dist-packages)
set(LTT_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the ltt package, relative to the prefix")
install(TARGETS _ltt LIBRARY DESTINATION ${LTT_PYTHON_INSTALL_DIR}/ltt)
install(FILES ${LTT_PYTHON_SOURCES} DESTINATION ${LTT_PYTHON_INSTALL_DIR}/ltt)

# pytest, one ctest entry per test file so that ctest runs them side by side
if(LTT_BUILD_TESTS)
  file(GLOB LTT_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${LTT_PYTHON_TESTS})
    get_filename_component(stem ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" short ${stem})
    add_test(NAME python.${short}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${short} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LTT_BINARY=$<TARGET_FILE:ltt>;LTT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
