# Every *_test.cc here joins the registry's test binary: a new registry entry's own tests are
# its own file, with nothing to add to this list.
file(GLOB LTT_REGISTRY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
ltt_test(ltt_registry_test
  SOURCES ${LTT_REGISTRY_TESTS}
  DEPS ltt_registry)
