ltt_test(ltt_teach_test
  SOURCES heuristic_teachers_test.cc advised_student_test.cc learned_teacher_test.cc
          teacher_files_test.cc teaching_end_to_end_test.cc
  DEPS ltt_teach ltt_pacman)
target_compile_definitions(ltt_teach_test PRIVATE
  LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
