# Statistics for reporting experiments: descriptives, t-tests, multiple comparisons, rank
# correlation, learning-curve areas and rliable-style aggregates with bootstrap intervals.
find_package(Boost 1.74 REQUIRED)

ltt_library(ltt_stats
  SOURCES validate.cc alternative.cc distributions.cc descriptives.cc t_test.cc
          multiple_comparisons.cc rank_correlation.cc learning_curve.cc score_matrix.cc
          aggregate.cc bootstrap.cc probability_of_improvement.cc power.cc
  DEPS ltt_core)

# Boost.Math is header-only and used only inside distributions.cc, so it is PRIVATE: our
# headers do not expose it. Includes of an imported target are SYSTEM, so warnings from
# Boost's headers do not trip -Werror.
target_link_libraries(ltt_stats PRIVATE Boost::headers)
