# Every source here is part of the layer: a new teacher is its own files plus its line in
# src/ltt/registry/registry.def, with nothing to add to this list.
file(GLOB LTT_TEACH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
ltt_library(ltt_teach
  SOURCES ${LTT_TEACH_SOURCES}
  DEPS ltt_learn)
