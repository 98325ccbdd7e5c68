ltt_test(ltt_gridworld_test
  SOURCES gridworld_test.cc value_iteration_test.cc gridworld_teaching_test.cc
  DEPS ltt_gridworld)
# its own binary: it replaces the global operator new to count allocations
ltt_test(ltt_gridworld_learning_test
  SOURCES gridworld_learning_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_gridworld)
# not a test: writes the advice maps of docs/results/gridworld (see docs/gridworld.md)
add_executable(ltt_gridworld_advice_map advice_map_main.cc)
target_link_libraries(ltt_gridworld_advice_map PRIVATE ltt_gridworld CLI11::CLI11)
ltt_configure_target(ltt_gridworld_advice_map)
