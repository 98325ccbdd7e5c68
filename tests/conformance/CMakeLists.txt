# The conformance harness: every registered domain and teacher against what the rest of ltt
# relies on (domain_conformance_test.cc, teacher_conformance_test.cc). Its own binary: it
# replaces the global operator new to count allocations.
ltt_test(ltt_conformance_test
  SOURCES domain_conformance_test.cc teacher_conformance_test.cc
          ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc
  DEPS ltt_run)
# the short-trained acting policy of the worked examples
target_include_directories(ltt_conformance_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
