add_executable(ltt main.cc progress.cc simulate.cc inspect.cc replay.cc bench.cc)
target_link_libraries(ltt PRIVATE ltt_game fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json)
ltt_configure_target(ltt)
