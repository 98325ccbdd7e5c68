ltt_test(ltt_report_test SOURCES report_test.cc DEPS ltt_report ltt_store)
