#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/store/study_export.h"

namespace acrl::store {

/// What exportStudyInto() did: the export, and what it found of an earlier, interrupted try.
struct FolderExport {
  ExportSummary summary;
  std::vector<std::string> leftovers;  ///< OutputFolder::leftovers(), for the user
};

/// exportStudy() into `target`, replaced whole or not at all (core/io/output_folder.h): the
/// files are written beside it and swapped in once all are on the disk; the user's own files
/// in `target` are kept. An empty `target` needs no `replace`. `program` heads the manifest
/// ("acrl-cli export", "acrl-studio"). On failure `failureNote`, when given, says what became of
/// `target` ("the earlier results in ... are kept as they were"). Throws as exportStudy() and
/// OutputFolder do. The command line's export and the studio's both go through here.
FolderExport exportStudyInto(const StudyDatabase& db, std::int64_t studyId,
                             const std::filesystem::path& target, bool replace,
                             const std::string& program, std::string* failureNote = nullptr,
                             const std::function<void(double)>& progress = {});

}  // namespace acrl::store
