ltt_test(ltt_analysis_test
  SOURCES test_store.cc store_stats_test.cc store_stats_errors_test.cc text_report_test.cc
          cli_test.cc
  DEPS ltt_run_stats ltt_store)
# cli_test.cc runs the real binary, so it must be built first
target_compile_definitions(ltt_analysis_test PRIVATE LTT_BINARY="$<TARGET_FILE:ltt>")
add_dependencies(ltt_analysis_test ltt)
