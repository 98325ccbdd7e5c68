# Analysis of a finished run's result store: what `ltt stats` reports, from the records'
# summaries, using the statistics library.
ltt_library(ltt_run_stats
  SOURCES store_stats.cc store_stats_json.cc text_table.cc store_stats_text.cc
  DEPS ltt_store ltt_stats fmt::fmt nlohmann_json::nlohmann_json)
