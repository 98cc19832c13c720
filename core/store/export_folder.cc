#include "core/store/export_folder.h"

#include "core/io/output_folder.h"

namespace acrl::store {

FolderExport exportStudyInto(const StudyDatabase& db, std::int64_t studyId,
                             const std::filesystem::path& target, bool replace,
                             const std::string& program, std::string* failureNote,
                             const std::function<void(double)>& progress) {
  std::error_code ec;
  OutputFolder out(target, replace || std::filesystem::is_empty(target, ec), program);
  if (failureNote) *failureNote = out.failureNote();
  FolderExport done;
  done.summary = exportStudy(db, studyId, out.dir(), false, progress);
  out.commit();
  done.leftovers = out.leftovers();
  return done;
}

}  // namespace acrl::store
