ltt_library(ltt_features
  SOURCES feature_set.cc corridor_map.cc depth_reach.cc junction_distances.cc depth_features.cc
          custom_features.cc custom_explorations.cc
  DEPS ltt_game)
