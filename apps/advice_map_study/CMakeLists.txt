# The gridworld advice-map study (docs/gridworld.md): it builds teachers by name, so it sits
# above the registry, with the applications.
ltt_library(ltt_gridworld_study
  SOURCES advice_map_study.cc advice_map_output.cc
  DEPS ltt_gridworld ltt_registry fmt::fmt)
target_include_directories(ltt_gridworld_study PUBLIC ${PROJECT_SOURCE_DIR}/apps)

# the program that writes the advice maps of docs/results/gridworld (docs/gridworld.md)
add_executable(ltt_gridworld_advice_map main.cc)
target_link_libraries(ltt_gridworld_advice_map PRIVATE ltt_gridworld_study CLI11::CLI11)
ltt_configure_target(ltt_gridworld_advice_map)
