ltt_library(ltt_learn
  SOURCES linear_q.cc learner.cc sarsa.cc q_lambda.cc r_learning.cc make_learner.cc
          training.cc policy_file.cc state_text.cc
  DEPS ltt_core ltt_features)
