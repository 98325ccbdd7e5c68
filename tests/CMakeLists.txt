add_library(ltt_test_support STATIC support/reference.cc)
target_include_directories(ltt_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ltt_test_support PUBLIC GTest::gtest ltt_core)
target_compile_definitions(ltt_test_support PRIVATE
  LTT_REFERENCE_DIR_DEFAULT="${LTT_REFERENCE_DIR}")
ltt_configure_target(ltt_test_support)

add_subdirectory(core)
add_subdirectory(game)
add_subdirectory(features)
add_subdirectory(learn)
add_subdirectory(store)
add_subdirectory(stats)
add_subdirectory(cli)
