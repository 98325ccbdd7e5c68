ltt_library(ltt_core SOURCES check.cc summary.cc text_file.cc)
