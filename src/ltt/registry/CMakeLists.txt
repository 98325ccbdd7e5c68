# The registry: every domain of LTT_DOMAINS (each declared by ltt_domain()), learner and
# teacher by name. domains.def is written from the domains declared, in LTT_DOMAINS order.
get_property(ltt_domain_entries GLOBAL PROPERTY LTT_DOMAIN_ENTRIES)
get_property(ltt_domain_libraries GLOBAL PROPERTY LTT_DOMAIN_LIBRARIES)
set(ltt_domains_def "// Generated from LTT_DOMAINS by src/ltt/registry/CMakeLists.txt; do not edit.\n")
foreach(entry IN LISTS ltt_domain_entries)
  string(APPEND ltt_domains_def "LTT_DOMAIN(${entry})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/ltt/registry/domains.def
     CONTENT "${ltt_domains_def}" @ONLY)

ltt_library(ltt_registry
  SOURCES registry.cc teacher_spec.cc student_spec.cc
  DEPS ltt_core ltt_learn ltt_teach ${ltt_domain_libraries})
target_include_directories(ltt_registry PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
