# allocation_counter.cc replaces the global operator new, to check a hot path allocates nothing
add_executable(ltt_example_new_student main.cc expected_sarsa.cc
               ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc)
target_include_directories(ltt_example_new_student PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(ltt_example_new_student PRIVATE ltt_run)
ltt_configure_target(ltt_example_new_student)
add_test(NAME example.new_student COMMAND ltt_example_new_student)
set_tests_properties(example.new_student PROPERTIES LABELS examples TIMEOUT 60)
