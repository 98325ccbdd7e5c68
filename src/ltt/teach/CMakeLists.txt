ltt_library(ltt_teach
  SOURCES acting_policy.cc advised_student.cc learned_teacher.cc predictive_advising.cc
          teacher_file.cc teacher_spec.cc teaching_run.cc
  DEPS ltt_learn)
