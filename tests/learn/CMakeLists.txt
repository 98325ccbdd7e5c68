ltt_test(ltt_learn_test
  SOURCES linear_q_test.cc toy_mdp_test.cc policy_file_test.cc learner_replay_test.cc
          learning_check_test.cc curve_csv_test.cc pacman_state_test.cc
  DEPS ltt_learn ltt_pacman)
