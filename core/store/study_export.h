#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/store/study_database.h"

namespace acrl::store {

/// What exportStudy() wrote.
struct ExportSummary {
  std::vector<std::string> files;  ///< file names written into the folder, in writing order
  std::int64_t studies = 0;
  std::int64_t participants = 0;
  std::int64_t runs = 0;           ///< rows of runs.csv (planned runs included)
  std::int64_t runsWithSteps = 0;  ///< rows of summary.csv
  std::int64_t steps = 0;          ///< rows of steps.csv
  std::int64_t presses = 0;        ///< rows of presses.csv
  std::int64_t notes = 0;          ///< rows of notes.csv
  std::int64_t calibrations = 0;   ///< rows of calibrations.csv
  std::int64_t emgSamples = 0;     ///< rows of emg.csv (0: the file was not written)
};

/// An output folder that exportStudy() may not write into: one that exists, is not empty and
/// `force` was not given, or a path that is not a folder. The message names the path.
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The names of every file exportStudy() may write; README.md ("Exporting a study") describes them.
const std::vector<std::string>& exportFileNames();

/// Throws ExportError unless exportStudy() may write into `outDir`: it does not exist, is an
/// empty folder, or is a folder and `force` is set. Touches nothing.
void checkExportDir(const std::filesystem::path& outDir, bool force);

/// Writes a study (or, with `studyId` 0, every run in the database, runs outside any study
/// included) as CSV files into `outDir`: runs.csv, summary.csv, steps.csv, presses.csv,
/// notes.csv (each run note: pauses and resumes with their reason and step, refused presses,
/// the experimenter's notes), calibrations.csv (each run's EMG calibration), participants.csv,
/// studies.csv, study_parameters.csv, and emg.csv when raw EMG was recorded.
/// The files are UTF-8 with '\n' line ends and a header row; a missing value is an empty field.
///
/// checkExportDir() rules apply; with `force`, the export files already in `outDir` are
/// removed first and any other file is left alone. Each file is written under a temporary name
/// and renamed once complete, so none is ever half-written. `progress` gets the fraction done,
/// 0..1, on the calling thread.
///
/// Reads only the study database: identities live in the consent store, which this never
/// opens. Throws ExportError (see above), StoreError (a database that cannot be read, or a run
/// whose parameters do not parse, naming the database) or FileError (naming the file).
ExportSummary exportStudy(const StudyDatabase& db, std::int64_t studyId,
                          const std::filesystem::path& outDir, bool force,
                          const std::function<void(double)>& progress = {});

}  // namespace acrl::store
