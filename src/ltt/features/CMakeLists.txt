ltt_library(ltt_features
  SOURCES feature_set.cc depth_features.cc custom_features.cc
  DEPS ltt_game)
