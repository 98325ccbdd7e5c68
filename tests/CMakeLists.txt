add_library(ltt_test_support STATIC support/reference.cc support/temp_dir.cc)
target_include_directories(ltt_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ltt_test_support PUBLIC GTest::gtest ltt_core)
target_compile_definitions(ltt_test_support PRIVATE
  LTT_REFERENCE_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/data/reference"
  LTT_FRAMEWORK_DIR_DEFAULT="${LTT_FRAMEWORK_DIR}")
ltt_configure_target(ltt_test_support)

add_subdirectory(architecture)
add_subdirectory(core)
add_subdirectory(learn)
# every domain's own tests: tests/domains/NAME for each of LTT_DOMAINS
foreach(domain IN LISTS LTT_DOMAINS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/domains/${domain}/CMakeLists.txt)
    add_subdirectory(domains/${domain})
  endif()
endforeach()
add_subdirectory(teach)
add_subdirectory(registry)
add_subdirectory(conformance)
add_subdirectory(vec)
add_subdirectory(store)
add_subdirectory(run)
add_subdirectory(stats)
add_subdirectory(analysis)
add_subdirectory(report)
add_subdirectory(cli)
if(LTT_BUILD_PLAY)
  add_subdirectory(play)
endif()
if(TARGET ltt-mpi)  # the MPI driver is optional (LTT_WITH_MPI)
  add_subdirectory(mpi)
endif()

# Every GoogleTest binary and nothing else: `cmake --build B --target ltt_unit_tests` is what
# the sanitizer stage of CI builds before `ctest -L unit`.
get_property(ltt_unit_test_targets GLOBAL PROPERTY LTT_UNIT_TEST_TARGETS)
add_custom_target(ltt_unit_tests DEPENDS ${ltt_unit_test_targets})
