# allocation_counter.cc replaces the global operator new, to check a hot path allocates nothing
add_executable(ltt_example_new_domain main.cc corridor_environment.cc corridor_domain.cc
               ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cc)
target_include_directories(ltt_example_new_domain PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(ltt_example_new_domain PRIVATE ltt_run)
ltt_configure_target(ltt_example_new_domain)
add_test(NAME example.new_domain COMMAND ltt_example_new_domain)
set_tests_properties(example.new_domain PROPERTIES LABELS examples TIMEOUT 60)
