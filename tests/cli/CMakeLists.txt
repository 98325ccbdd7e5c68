# Tests that drive the real ltt binary.
add_test(NAME cli.experiments_validate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments_validate_test.sh $<TARGET_FILE:ltt>
                 ${PROJECT_SOURCE_DIR}/experiments)
add_test(NAME cli.reproduce_tiny
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_tiny_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.arm_matrix_stores
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/arm_matrix_stores_test.sh $<TARGET_FILE:ltt>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME cli.bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.curve_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/curve_files_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.cohort COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cohort_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.gaps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gaps_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.learned_teaching
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/learned_teaching_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.dump_states
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dump_states_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.playthrough
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/playthrough_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.playthrough_checker
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/playthrough_checker_test.sh $<TARGET_FILE:ltt>)
list(LENGTH LTT_DOMAINS ltt_domain_count)
add_test(NAME cli.list_domains
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/list_domains_test.sh $<TARGET_FILE:ltt>
                 ${ltt_domain_count})
add_test(NAME cli.progress
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.pacman_unchanged
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pacman_unchanged_test.sh $<TARGET_FILE:ltt>
                 ${PROJECT_SOURCE_DIR}/tests/golden/pacman-small)
# heuristic and learned teachers on both Pac-Man students, against the export made before
# the speed work: every result must stay the same to the bit
add_test(NAME cli.pacman_mixed_unchanged
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pacman_unchanged_test.sh $<TARGET_FILE:ltt>
                 ${PROJECT_SOURCE_DIR}/tests/golden/pacman-mixed)
add_test(NAME cli.bench_steps
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_steps_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.plot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.watch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/watch_test.sh $<TARGET_FILE:ltt>
                              ${PROJECT_SOURCE_DIR}/data/policies/acting-custom-q.policy)
add_test(NAME cli.install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${PROJECT_VERSION})
set_tests_properties(cli.experiments_validate cli.reproduce_tiny cli.arm_matrix_stores
                     cli.bad_inputs cli.curve_files cli.cohort
                     cli.gaps cli.install cli.dump_states cli.playthrough cli.playthrough_checker
                     cli.list_domains cli.progress cli.plot cli.watch
                     cli.pacman_unchanged cli.pacman_mixed_unchanged cli.learned_teaching
                     cli.bench_steps PROPERTIES LABELS cli TIMEOUT 600)
# The figure script's styles and a figure from synthetic data, with Debian's python3.
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME cli.plot_report
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plot_report_test.py
                   ${PROJECT_SOURCE_DIR}/scripts/plot_report.py)
  set_tests_properties(cli.plot_report PROPERTIES LABELS cli TIMEOUT 120)
  # the budget-sweep tables and figures on a tiny run of the Mountain Car sweep
  add_test(NAME cli.plot_sweep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_sweep_test.sh $<TARGET_FILE:ltt>
                   ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py
                   ${PROJECT_SOURCE_DIR}/experiments/budget-sweep-mountain-car.toml)
  set_tests_properties(cli.plot_sweep PROPERTIES LABELS cli TIMEOUT 300)
  # the open questions' experiment files run at tiny scale, the budget sweep's tables
  add_test(NAME cli.open_questions_tiny
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/open_questions_tiny_test.sh $<TARGET_FILE:ltt>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.open_questions_tiny PROPERTIES LABELS cli TIMEOUT 300)
endif()
