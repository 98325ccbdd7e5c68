ltt_test(ltt_mountain_car_test
  SOURCES mountain_car_test.cc mountain_car_state_test.cc tile_coding_test.cc
  DEPS ltt_mountain_car)
# its own binary: it replaces the global operator new to count allocations
ltt_test(ltt_mountain_car_learning_test
  SOURCES mountain_car_learning_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_mountain_car ltt_learn)
ltt_test(ltt_mountain_car_teaching_test
  SOURCES mountain_car_teaching_test.cc
  DEPS ltt_mountain_car ltt_teach)
ltt_test(ltt_mountain_car_timeout_test
  SOURCES mountain_car_timeout_test.cc
  DEPS ltt_mountain_car ltt_learn ltt_registry)
