ltt_library(ltt_pacman
  SOURCES pacman_environment.cc learner_replay.cc
  DEPS ltt_game ltt_features ltt_learn)
