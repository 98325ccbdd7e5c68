ltt_library(ltt_pacman
  SOURCES pacman_environment.cc learner_replay.cc pacman_domain.cc
  DEPS ltt_game ltt_features ltt_learn ltt_teach)
