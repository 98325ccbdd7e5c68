# Tests of the MPI driver; added only when ltt-mpi is built.
ltt_test(ltt_mpi_wire_test SOURCES job_wire_test.cc DEPS ltt_run_mpi)

add_executable(ltt_compare_stores compare_stores.cc)
target_link_libraries(ltt_compare_stores PRIVATE ltt_run_mpi)
ltt_configure_target(ltt_compare_stores)

add_test(NAME mpi_matches_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_matches_threads.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:ltt> $<TARGET_FILE:ltt-mpi> $<TARGET_FILE:ltt_compare_stores>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_matches_threads)
set_tests_properties(mpi_matches_threads PROPERTIES
  LABELS "mpi;integration" TIMEOUT 900
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
