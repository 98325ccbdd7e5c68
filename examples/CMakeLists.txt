# The worked examples of docs/extending.md: each builds one program on ltt that registers
# its own teacher, learner or domain at run time and checks it; ctest runs them (label
# examples).
add_subdirectory(new_teacher)
add_subdirectory(new_student)
add_subdirectory(new_domain)
