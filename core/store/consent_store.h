#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace acrl::store {

/// One participant's consent: the only place a participant's name is ever stored.
struct ConsentRecord {
  std::int64_t id = 0;
  std::string participantCode;
  std::string fullName;  ///< as typed by the participant
  std::string signedUtc;
  std::string formVersion;
  std::string formSha256;
  std::vector<std::string> itemsAgreed;
  bool experimenterConfirmed = false;
  std::string confirmedUtc;
  std::string withdrawnUtc;  ///< empty unless withdrawn
};

/// The consent records, in an SQLite file of their own, apart from the pseudonymous study
/// database: exports and the study database never touch it. On withdrawal the record is
/// kept, with the withdrawal date, as ethics boards require.
///
/// Thread contract: one instance per thread (as StudyDatabase).
class ConsentStore {
 public:
  /// Opens or creates the consent file; a new one is readable by its owner only (as are its
  /// -wal and -shm files), in a folder made 0700. Throws StoreError (store_error.h), before
  /// anything is written, for a file that is not a consent store (a study database, another
  /// application's SQLite file) or was written by a newer version.
  explicit ConsentStore(const std::string& path);
  ~ConsentStore();
  ConsentStore(const ConsentStore&) = delete;
  ConsentStore& operator=(const ConsentStore&) = delete;

  const std::string& path() const { return m_path; }
  /// Non-empty when the existing file can be read by other users of the computer: says so and
  /// how to make it private. The application shows it.
  const std::string& permissionWarning() const { return m_warning; }

  /// Records a consent (signed now). Throws StoreError unless the name is non-empty, at least
  /// one item is agreed, and the experimenter confirmed.
  std::int64_t record(const ConsentRecord& consent);
  /// The participant's valid consent for `formVersion`: confirmed and not withdrawn.
  std::optional<ConsentRecord> validConsent(const std::string& participantCode,
                                            const std::string& formVersion) const;
  /// Marks the participant's consents withdrawn today; returns how many.
  int markWithdrawn(const std::string& participantCode);
  std::vector<ConsentRecord> records() const;

 private:
  std::string m_path;
  std::string m_warning;
  std::string m_connection;
};

}  // namespace acrl::store
