#pragma once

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

}  // namespace acrl::store
