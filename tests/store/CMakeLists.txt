ltt_test(ltt_store_test
  SOURCES store_test_util.cc result_store_test.cc store_errors_test.cc merge_test.cc
          store_lock_test.cc store_read_only_test.cc
          export_csv_test.cc summaries_test.cc
  DEPS ltt_store)
