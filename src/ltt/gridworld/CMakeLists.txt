ltt_library(ltt_gridworld
  SOURCES gridworld.cc gridworld_environment.cc gridworld_student.cc value_iteration.cc
          advice_map_teacher.cc gridworld_domain.cc
  DEPS ltt_core ltt_learn ltt_teach fmt::fmt)
# the advice-map study builds teachers by name, so it sits above the registry
ltt_library(ltt_gridworld_study
  SOURCES advice_map_study.cc advice_map_output.cc
  DEPS ltt_gridworld ltt_registry fmt::fmt)
