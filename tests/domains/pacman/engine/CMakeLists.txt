ltt_test(ltt_game_test
  SOURCES maze_test.cc maze_reference_test.cc maze_text_test.cc ghost_distance_test.cc
          rules_test.cc state_string_test.cc engine_replay_test.cc random_playout_test.cc
          score_distribution_test.cc
  DEPS ltt_game)
