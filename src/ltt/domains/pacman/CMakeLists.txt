# Ms. Pac-Man: the engine (engine/), its two feature sets (features/) and the domain itself.
add_subdirectory(engine)
add_subdirectory(features)
ltt_domain(NAME pacman ENTRY PacmanDomain
  SOURCES pacman_environment.cc learner_replay.cc pacman_domain.cc
  DEPS ltt_game ltt_features ltt_learn ltt_teach)
