find_package(SQLite3 REQUIRED)

ltt_library(ltt_store
  SOURCES sqlite_handle.cc store_lock.cc schema.cc result_store.cc merge.cc csv_writer.cc
          export_csv.cc summaries.cc
  DEPS ltt_core SQLite::SQLite3 nlohmann_json::nlohmann_json)
