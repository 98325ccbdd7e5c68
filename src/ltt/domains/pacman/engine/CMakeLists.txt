# Maze A is compiled in from its text file, so the binary needs no data folder.
set(LTT_MAZE_A_FILE ${PROJECT_SOURCE_DIR}/data/mazes/a.maze)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LTT_MAZE_A_FILE})
file(READ ${LTT_MAZE_A_FILE} LTT_MAZE_A_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/maze_a_text.cc
     CONTENT "// Generated from data/mazes/a.maze at configure time; do not edit.\nnamespace ltt {\nextern const char* const kMazeAText;\nconst char* const kMazeAText = R\"ltt_maze(@LTT_MAZE_A_TEXT@)ltt_maze\";\n}  // namespace ltt\n"
     @ONLY)

ltt_library(ltt_game
  SOURCES move.cc maze.cc maze_text.cc ghost_distance.cc ghost_distance_index.cc maze_a.cc
          ${CMAKE_CURRENT_BINARY_DIR}/maze_a_text.cc
          rules.cc game.cc ghosts.cc pacman_controllers.cc state_string.cc playout.cc render.cc
          engine_replay.cc
  DEPS ltt_core)
