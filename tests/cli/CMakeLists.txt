# Tests that drive the real ltt binary.
add_test(NAME cli.experiments_validate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments_validate_test.sh $<TARGET_FILE:ltt>
                 ${PROJECT_SOURCE_DIR}/experiments)
add_test(NAME cli.reproduce_tiny
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_tiny_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.curve_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/curve_files_test.sh $<TARGET_FILE:ltt>)
add_test(NAME cli.gaps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gaps_test.sh $<TARGET_FILE:ltt>)
set_tests_properties(cli.experiments_validate cli.reproduce_tiny cli.bad_inputs cli.curve_files
                     cli.gaps
                     PROPERTIES LABELS cli TIMEOUT 600)
