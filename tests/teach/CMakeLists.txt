ltt_test(ltt_teach_test
  SOURCES heuristic_teachers_test.cc advised_student_test.cc advising_session_test.cc
          file_domains_test.cc
          learned_teacher_test.cc
          teacher_files_test.cc teaching_end_to_end_test.cc predictive_advising_test.cc
          optimal_teaching_test.cc afterstate_value_test.cc sparse_sarsa_test.cc
          zimmer_state_tiles_test.cc zimmer_teacher_test.cc
  DEPS ltt_teach ltt_pacman ltt_run)
target_compile_definitions(ltt_teach_test PRIVATE
  LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# its own binary: it replaces the global operator new to count allocations
ltt_test(ltt_teach_alloc_test
  SOURCES no_allocation_test.cc ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_teach ltt_pacman ltt_run)
target_compile_definitions(ltt_teach_alloc_test PRIVATE
  LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ltt_teach_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
