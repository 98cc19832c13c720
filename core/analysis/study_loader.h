#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/analysis/study_data.h"

namespace acrl::store {
class StudyDatabase;
}

namespace acrl::analysis {

/// A study or batch folder that cannot be analysed; what() names it and says why.
class AnalysisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs loaded so far, and the total to load.
using LoadProgress = std::function<void(int done, int total)>;

/// Loads a study's runs from its database. Analysed: complete runs of kind 'session' for C, CF
/// and F (one per participant and condition, the first complete one) and complete runs of kind
/// 'simulated' for simC and simCF, each with its own stored parameters. Every other run of the
/// study (planned, running, aborted, interrupted, practice, no steps, a second complete run, a
/// different window length) is listed in `excluded` with the reason. Throws AnalysisError for a
/// study id the database does not hold and for a database that cannot be read.
StudyData loadStudy(const store::StudyDatabase& db, std::int64_t studyId,
                    const LoadProgress& progress = {});

/// Loads an `acrl-cli batch` (or merge) output folder: parameters.txt, runs.csv and the per-run
/// step CSVs it lists. Only the simulated conditions are analysed; rows of participant
/// conditions and rows without a step CSV (--no-steps) are excluded. Throws AnalysisError naming
/// the folder or file that is missing or malformed.
StudyData loadBatchFolder(const std::filesystem::path& dir, const LoadProgress& progress = {});

}  // namespace acrl::analysis
