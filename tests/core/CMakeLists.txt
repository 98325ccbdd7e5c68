ltt_test(ltt_core_test SOURCES bits_test.cc rng_test.cc check_test.cc distribution_test.cc summary_test.cc text_file_test.cc nearest_name_test.cc number_test.cc fnv1a_test.cc DEPS ltt_core)
