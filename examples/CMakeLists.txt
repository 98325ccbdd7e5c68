# The worked examples of docs/extending.md: each builds one program on ltt that registers
# its own teacher, learner or domain at run time and checks it; ctest runs them (label
# examples).
add_subdirectory(new_teacher)
add_subdirectory(new_student)
add_subdirectory(new_domain)

# docs/extending.md quotes the examples: its excerpts must stay copies of them
find_program(LTT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LTT_PYTHON3)
  add_test(NAME example.docs_excerpts
           COMMAND ${LTT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_excerpts.py
                   ${PROJECT_SOURCE_DIR}/docs/extending.md ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(example.docs_excerpts PROPERTIES LABELS examples TIMEOUT 30)
endif()
