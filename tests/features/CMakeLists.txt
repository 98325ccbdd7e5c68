ltt_test(ltt_features_test
  SOURCES feature_reference_test.cc feature_rules_test.cc
  DEPS ltt_features ltt_learn)
