#pragma once

#include <string>

#include "core/io/json.h"
#include "core/power/power_design.h"
#include "core/power/replication.h"

namespace acrl::power {

/// The power analysis as tasks for a task runner (a sweep's plan.json and its per-task result
/// files, docs/design.md section 4, Power analysis): the design travels as JSON, each task is
/// one replication (participants, index) run by runReplication(), and its result comes back as
/// JSON, to be gathered by powerPoint().

/// {"population": {population file}, "parameters": {...}, "measure", "test", "pair": [A, B],
///  "alpha", "null"}.
JsonValue powerDesignJson(const PowerDesign& design);
/// Reads powerDesignJson()'s format; checkDesign() applies. Throws std::invalid_argument naming
/// `sourceName` and the key for a missing or wrong member (and PopulationError, ParameterError
/// for a population or parameters that are refused).
PowerDesign powerDesignFromJson(const JsonValue& json, const std::string& sourceName);

/// {"participants", "replication", "seed" (text, exact), "n", "tested", "statistic", "p",
///  "rejected"}.
JsonValue replicationResultJson(const ReplicationResult& result);
/// Reads replicationResultJson()'s format. Throws std::invalid_argument naming `sourceName`.
ReplicationResult replicationResultFromJson(const JsonValue& json, const std::string& sourceName);

}  // namespace acrl::power
