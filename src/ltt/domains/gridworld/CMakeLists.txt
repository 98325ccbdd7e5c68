ltt_domain(NAME gridworld ENTRY GridworldDomain
  SOURCES gridworld.cc gridworld_environment.cc gridworld_student.cc value_iteration.cc
          advice_map_teacher.cc gridworld_domain.cc
  DEPS ltt_core ltt_learn ltt_teach fmt::fmt)
