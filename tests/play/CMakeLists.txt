# ltt play: the session and store logic, the JSON API over loopback, a load test, the real
# binary's command line and the page in a real (headless) browser.
ltt_test(ltt_play_test SOURCES play_session_test.cc session_table_test.cc play_api_test.cc
         hint_advisor_test.cc DEPS ltt_play
         PkgConfig::HTTPLIB)
target_compile_definitions(ltt_play_test PRIVATE LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bounded in time: LTT_PLAY_LOAD_SECONDS=20 for the long version (docs/human-study.md)
add_executable(ltt_play_load_test play_load_test.cc)
target_link_libraries(ltt_play_load_test PRIVATE ltt_play PkgConfig::HTTPLIB GTest::gtest
                      GTest::gtest_main ltt_test_support)
target_compile_definitions(ltt_play_load_test PRIVATE LTT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ltt_configure_target(ltt_play_load_test)
# Timing is checked only in an optimised build without sanitizers, and the test runs alone
# (RUN_SERIAL), so that other tests on the same cores do not decide it.
if(LTT_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(LTT_PLAY_CHECK_PACE 0)
else()
  set(LTT_PLAY_CHECK_PACE 1)
endif()
add_test(NAME play.load COMMAND ltt_play_load_test)
set_tests_properties(play.load PROPERTIES LABELS "play;load" TIMEOUT 120 RUN_SERIAL TRUE
                     ENVIRONMENT "LTT_PLAY_LOAD_SECONDS=5;LTT_PLAY_LOAD_CHECK_PACE=${LTT_PLAY_CHECK_PACE}")

find_program(LTT_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_DEBIAN_PYTHON3)
  add_test(NAME play.cli
           COMMAND ${LTT_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:ltt>
                   ${PROJECT_SOURCE_DIR}/data/policies/paper-acting-custom-q.policy)
  add_test(NAME play.browser
           COMMAND ${LTT_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                   $<TARGET_FILE:ltt>
                   ${PROJECT_SOURCE_DIR}/data/policies/paper-acting-custom-q.policy
                   ${CMAKE_CURRENT_BINARY_DIR}/play-hint.png)
  # the browser test skips (exit 77) when chromium or python3-websocket is absent
  set_tests_properties(play.cli play.browser PROPERTIES LABELS "play;cli" TIMEOUT 180)
  set_tests_properties(play.browser PROPERTIES SKIP_RETURN_CODE 77)
endif()
