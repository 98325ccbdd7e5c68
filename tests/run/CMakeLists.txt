set(run_test_sources
    run_test_util.cc experiment_config_test.cc plan_test.cc runner_test.cc same_teachers_test.cc
    arm_matrix_test.cc job_cost_test.cc trial_spec_test.cc cohort_trial_test.cc)
# crash_test.cc kills and resumes the real ltt binary, an end-to-end check like the cli
# suites: it runs in the plain build only, so that the sanitizer stages build the unit tests
# without the whole command-line program
if(NOT LTT_SANITIZE)
  list(APPEND run_test_sources crash_test.cc)
endif()
ltt_test(ltt_run_test SOURCES ${run_test_sources} DEPS ltt_run)
# the examples' short acting-policy training, for the cohort tests
target_include_directories(ltt_run_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/common)
# the shipped acting policy, and the real ltt binary that the crash test kills and resumes
target_compile_definitions(ltt_run_test PRIVATE LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(NOT LTT_SANITIZE)
  target_compile_definitions(ltt_run_test PRIVATE LTT_BINARY="$<TARGET_FILE:ltt>")
  add_dependencies(ltt_run_test ltt)
endif()

# the default budget and each learner hyperparameter's name are written once in the sources
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME run.written_once
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_written_once.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(run.written_once PROPERTIES LABELS unit TIMEOUT 30)
endif()
