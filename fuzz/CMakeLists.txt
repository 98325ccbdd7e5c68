# libFuzzer targets for every parser of user input (configure with clang and -DLTT_FUZZ=ON;
# scripts/fuzz.sh builds and runs them). Each target treats ltt::Error as the expected
# answer to bad input; any crash, other exception, sanitizer report or hang is a bug.
function(ltt_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  ltt_configure_target(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

ltt_fuzzer(fuzz_maze_text ltt_game)
ltt_fuzzer(fuzz_state_string ltt_game ltt_features)
ltt_fuzzer(fuzz_policy_file ltt_registry)
ltt_fuzzer(fuzz_teacher_file ltt_teach)
ltt_fuzzer(fuzz_specs ltt_registry)
ltt_fuzzer(fuzz_experiment_toml ltt_run)
