# The include rules of docs/architecture.md's layer table, over every file of src/ and apps/,
# and the checker itself on a made-up tree.
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME architecture.include_rules
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_test.py
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME architecture.include_rules_checker
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_test.py --self-test)
  set_tests_properties(architecture.include_rules architecture.include_rules_checker
                       PROPERTIES LABELS unit TIMEOUT 60)
endif()
