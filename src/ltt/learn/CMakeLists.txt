# Every source here is part of the layer: a new learning algorithm is its own files plus its
# line in src/ltt/learn/learners.def, with nothing to add to this list.
file(GLOB LTT_LEARN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
ltt_library(ltt_learn
  SOURCES ${LTT_LEARN_SOURCES}
  DEPS ltt_core)
