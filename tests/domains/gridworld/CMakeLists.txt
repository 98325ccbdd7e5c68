ltt_test(ltt_gridworld_test
  SOURCES gridworld_test.cc gridworld_state_test.cc value_iteration_test.cc gridworld_teaching_test.cc
  DEPS ltt_gridworld_study)
# its own binary: it replaces the global operator new to count allocations
ltt_test(ltt_gridworld_learning_test
  SOURCES gridworld_learning_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_gridworld)
# the study program and the plot script end to end, with Debian's python3
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME gridworld.plot
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plot_gridworld_test.py
                   $<TARGET_FILE:ltt_gridworld_advice_map>
                   ${PROJECT_SOURCE_DIR}/scripts/plot_gridworld.py)
  set_tests_properties(gridworld.plot PROPERTIES LABELS cli TIMEOUT 120)
endif()
