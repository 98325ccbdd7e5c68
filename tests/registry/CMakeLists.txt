ltt_test(ltt_registry_test
  SOURCES registry_test.cc every_teacher_on_every_domain_test.cc param_schema_test.cc
          ask_uncertain_test.cc
  DEPS ltt_registry)
