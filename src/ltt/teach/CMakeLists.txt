ltt_library(ltt_teach
  SOURCES acting_policy.cc advised_student.cc learned_teacher.cc learned_teacher_entries.cc
          predictive_advising.cc early_advising.cc every_n_steps.cc importance_advising.cc
          teacher_file.cc teaching_run.cc ask_uncertain.cc
  DEPS ltt_learn)
