# ltt play: games in the browser with a teacher's hints, and their human-study store.
# cpp-httplib is Debian's libcpp-httplib-dev: a header and a shared library, built with the
# defines its pkg-config file gives (they change the classes' layout, so they are required).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

set(LTT_PLAY_PAGE ${PROJECT_SOURCE_DIR}/data/play/index.html)
set(LTT_PLAY_PAGE_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/play/play_page.inc)
add_custom_command(
  OUTPUT ${LTT_PLAY_PAGE_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${LTT_PLAY_PAGE} -DOUT=${LTT_PLAY_PAGE_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${LTT_PLAY_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the play page")

ltt_library(ltt_play
  SOURCES play_config.cc hint_advisor.cc greedy_agent.cc play_session.cc game_record.cc
          study_store.cc state_json.cc session_table.cc guarded_http.cc play_server.cc ${LTT_PLAY_PAGE_INC}
  DEPS ltt_pacman ltt_teach ltt_registry ltt_store ltt_run fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(ltt_play PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_include_directories(ltt_play PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# httplib's header comes in as SYSTEM: warnings are errors on our code only
target_include_directories(ltt_play SYSTEM PRIVATE ${HTTPLIB_INCLUDE_DIRS})
target_compile_options(ltt_play PRIVATE ${HTTPLIB_CFLAGS_OTHER})
target_link_libraries(ltt_play PRIVATE PkgConfig::HTTPLIB)
