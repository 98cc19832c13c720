#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace acrl::store {

/// One step of the study database's schema: the statements that take a database from
/// version `version - 1` to `version`. Issue-by-issue growth of the schema is a list of these,
/// applied in order, each in its own transaction; PRAGMA user_version records how far a file
/// has come.
struct Migration {
  int version;
  std::vector<std::string> statements;
};

/// Every migration, oldest first. The schema lives here and nowhere else.
const std::vector<Migration>& migrations();

/// The version a database has once every migration is applied.
int latestSchemaVersion();

/// For a file of an older schema `version` read through a read-only connection: the statements
/// (TEMP views, written to no file) that let it be read as the latest schema in place, where
/// every later migration only added columns that are NULL in an older file's rows. Empty where
/// the file must be read from a migrated copy instead.
std::vector<std::string> readInPlaceAsLatest(int version);

/// PRAGMA application_id of a study database, "ACRL" in ASCII: set when it is created or
/// migrated, so that the application knows its own files from other programs' SQLite files.
constexpr std::int32_t kStudyApplicationId = 0x4143524C;
/// PRAGMA application_id of a consent store, "ACRC" in ASCII.
constexpr std::int32_t kConsentApplicationId = 0x41435243;
/// The consent store's PRAGMA user_version (its one table has not changed yet).
constexpr int kConsentSchemaVersion = 1;

/// Every table a study database has had, in any version: a file without an application_id
/// (written before there was one) is recognised as a study database by holding only these.
const std::set<std::string>& studyTables();

}  // namespace acrl::store
