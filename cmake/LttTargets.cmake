# Helpers that give every ltt target the same warnings, sanitizers and include root.
# Warnings are errors on our own targets only; third-party headers come in as SYSTEM.

set(LTT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Werror
    # g++ 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329)
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# LTT_FUZZ (clang only) builds the libFuzzer targets of fuzz/; every ltt target then gets
# address and undefined-behaviour sanitizers and libFuzzer's coverage instrumentation.
option(LTT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(LTT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LTT_FUZZ needs clang: CC=clang-14 CXX=clang++-14 cmake ... -DLTT_FUZZ=ON")
  endif()
  if(NOT LTT_SANITIZE)
    set(LTT_SANITIZE "address,undefined")
  endif()
endif()

function(ltt_configure_target target)
  target_compile_options(${target} PRIVATE ${LTT_WARNINGS})
  # no fused multiply-add: replays of the reference must round exactly as it does
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(LTT_SANITIZE)
    # sanitizer instrumentation makes g++ 12 report false null dereferences inside std::string
    target_compile_options(${target} PRIVATE -Wno-null-dereference)
    target_compile_options(${target} PRIVATE -fsanitize=${LTT_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all
                                             $<$<BOOL:${LTT_FUZZ}>:-fsanitize=fuzzer-no-link>)
    target_link_options(${target} PUBLIC -fsanitize=${LTT_SANITIZE})
  endif()
endfunction()

# ltt_library(NAME SOURCES... DEPS ...): one static library per layer.
function(ltt_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  ltt_configure_target(${name})
endfunction()

# ltt_test(NAME SOURCES... DEPS ...): one GoogleTest binary, discovered by ctest.
function(ltt_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main ltt_test_support)
  ltt_configure_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  # every unit-test binary, for the ltt_unit_tests target (the sanitizer stages build only them)
  set_property(GLOBAL APPEND PROPERTY LTT_UNIT_TEST_TARGETS ${name})
endfunction()

# ltt_domain(NAME name ENTRY Entry SOURCES ... DEPS ...): the library ltt_<name> of the domain
# in this folder, whose source files define DomainEntry <Entry>Entry(). The registry lists every
# domain so declared (in LTT_DOMAINS order) and links its library; tests/domains/<name>/ holds
# its tests, which tests/CMakeLists.txt adds for every domain.
function(ltt_domain)
  cmake_parse_arguments(ARG "" "NAME;ENTRY" "SOURCES;DEPS" ${ARGN})
  ltt_library(ltt_${ARG_NAME} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS})
  set_property(GLOBAL APPEND PROPERTY LTT_DOMAIN_ENTRIES ${ARG_ENTRY})
  set_property(GLOBAL APPEND PROPERTY LTT_DOMAIN_LIBRARIES ltt_${ARG_NAME})
endfunction()
