ltt_library(ltt_vec
  SOURCES vector_environment.cc
  DEPS ltt_core ltt_learn ltt_registry)
find_package(Threads REQUIRED)
target_link_libraries(ltt_vec PUBLIC Threads::Threads)
