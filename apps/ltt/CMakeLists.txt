add_executable(ltt main.cc progress.cc simulate.cc inspect.cc replay.cc bench.cc train.cc
               evaluate.cc watch.cc teach.cc gaps.cc optimal_teacher.cc run.cc report.cc plot.cc
               stats.cc export.cc merge.cc list.cc playthrough.cc teach_cohort.cc usage_errors.cc)
target_link_libraries(ltt PRIVATE ltt_game ltt_features ltt_learn ltt_pacman ltt_teach ltt_registry ltt_vec ltt_run ltt_report ltt_run_stats ltt_store ltt_core fmt::fmt CLI11::CLI11
                      nlohmann_json::nlohmann_json)
ltt_configure_target(ltt)
if(LTT_BUILD_PLAY)
  target_sources(ltt PRIVATE play.cc)
  target_link_libraries(ltt PRIVATE ltt_play)
  target_compile_definitions(ltt PRIVATE LTT_WITH_PLAY)
endif()
target_compile_definitions(ltt PRIVATE LTT_VERSION="${PROJECT_VERSION}" LTT_GIT_COMMIT="${LTT_GIT_COMMIT}")
# cmake --install BUILD [--prefix P]: P/bin/ltt, and the shipped data (maze, acting policies)
# in P/share/ltt
install(TARGETS ltt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ltt)
