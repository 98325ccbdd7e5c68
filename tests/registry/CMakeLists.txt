# Every *_test.cc here joins the registry's test binary: a new registry entry's own tests are
# its own file, with nothing to add to this list.
file(GLOB LTT_REGISTRY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
ltt_test(ltt_registry_test
  SOURCES ${LTT_REGISTRY_TESTS}
  DEPS ltt_run)

# the two teachers added to prove the registry stay their own files plus a registry line each
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME registry.teachers_self_contained
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(registry.teachers_self_contained PROPERTIES LABELS unit TIMEOUT 30)
endif()

# the short-trained acting policy of the worked examples serves these tests too
target_include_directories(ltt_registry_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
