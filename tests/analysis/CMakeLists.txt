set(analysis_test_sources test_store.cc store_stats_test.cc store_stats_errors_test.cc
                          text_report_test.cc)
# cli_test.cc runs the real binary (an end-to-end check, in the plain build only: the
# sanitizer stages build the unit tests without the command-line program)
if(NOT LTT_SANITIZE)
  list(APPEND analysis_test_sources cli_test.cc)
endif()
ltt_test(ltt_analysis_test SOURCES ${analysis_test_sources} DEPS ltt_run_stats ltt_store)
if(NOT LTT_SANITIZE)
  target_compile_definitions(ltt_analysis_test PRIVATE LTT_BINARY="$<TARGET_FILE:ltt>")
  add_dependencies(ltt_analysis_test ltt)
endif()
