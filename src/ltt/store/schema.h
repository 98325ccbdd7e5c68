// The store's tables and their version. PRAGMA user_version is the schema version: a file
// with a newer one is refused rather than misread, and a future version can migrate older
// ones in place.
#pragma once

#include "ltt/store/records.h"
#include "ltt/store/sqlite_handle.h"

namespace ltt::store_detail {

inline constexpr int kSchemaVersion = 1;

// True for a database without any tables: a new (or zero-length) file that may be made a store.
bool IsEmptyDatabase(Database& db);
// Creates the tables and writes the manifest; run inside the caller's transaction so a crash
// leaves either an empty file or a complete store.
void CreateSchema(Database& db, const Manifest& manifest);
// Throws ltt::Error naming the path unless db is a store of a schema this code reads.
void CheckSchema(Database& db);
Manifest ReadManifest(Database& db);

}  // namespace ltt::store_detail
