ltt_test(ltt_features_test
  SOURCES feature_reference_test.cc feature_rules_test.cc fast_features_test.cc per_maze_test.cc
          simple_features.cc
  DEPS ltt_features ltt_learn ltt_pacman)
target_compile_definitions(ltt_features_test PRIVATE LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# its own binary: it replaces the global operator new to count allocations
ltt_test(ltt_features_alloc_test
  SOURCES no_allocation_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_features ltt_learn ltt_pacman)
