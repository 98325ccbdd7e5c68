ltt_library(ltt_registry
  SOURCES registry.cc teacher_spec.cc student_spec.cc trial.cc
  DEPS ltt_core ltt_learn ltt_teach ltt_pacman ltt_mountain_car ltt_gridworld)
