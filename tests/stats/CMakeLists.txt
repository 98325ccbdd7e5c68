ltt_test(ltt_stats_test
  SOURCES distributions_test.cc descriptives_test.cc t_test_test.cc
          multiple_comparisons_test.cc rank_correlation_test.cc learning_curve_test.cc
          aggregate_test.cc bootstrap_test.cc probability_of_improvement_test.cc
          power_test.cc
  DEPS ltt_stats)
