ltt_test(ltt_vec_test
  SOURCES vector_environment_test.cc
  DEPS ltt_vec)
