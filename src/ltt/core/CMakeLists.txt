ltt_library(ltt_core SOURCES number.cc check.cc distribution.cc nearest_name.cc summary.cc text_file.cc
  line_file.cc toml_keys.cc param_schema.cc named_entries.cc)
