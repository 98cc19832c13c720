#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace acrl {

/// An output folder that cannot be used as asked: it exists and `replace` is off, it is not a
/// folder, or the user's own file stands where a new result would go. what() names the path.
/// Nothing was changed.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command's results folder, replaced whole or not at all. The results are written into a
/// temporary folder beside the target, `.NAME.partial-PID`; commit() syncs every file and
/// folder to the disk, writes a manifest (`.acrl-manifest`: size, hash (ContentHash) and path
/// of every file the program wrote; the manifests of earlier versions, with FNV-1a hashes, are
/// still honoured), and only then swaps the new folder in: the old one is renamed
/// aside (`.NAME.old-PID`), the new one renamed into place, the user's own files (everything
/// the old manifest does not list, or, in a folder without a manifest, every file the new
/// results do not replace) moved over into it, and only the files the old manifest lists are
/// removed. A crash, a kill or a full disk before the swap leaves the old folder as it was.
///
/// Leftovers of an earlier try that was killed (its process gone) are dealt with when the next
/// OutputFolder for the same target is made: a `.partial` one is removed (it only ever holds
/// the program's results), an `.old` one is finished (put back, or its user files moved over);
/// leftovers() says what was done, for the user.
///
/// Destroyed without commit(), the temporary folder and what is in it are removed.
/// Throws OutputFolderError (refusals, before anything is written) and FileError (text_file.h,
/// a file or folder that cannot be written, named). Not thread-safe.
class OutputFolder {
 public:
  static constexpr const char* kManifestName = ".acrl-manifest";

  /// Refuses an existing `target` without `replace`, and one that is not a folder; deals with
  /// leftovers; creates the temporary folder. `program` heads the manifest ("acrl-cli batch").
  OutputFolder(std::filesystem::path target, bool replace, std::string program);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The refusals of the constructor alone; touches nothing.
  static void check(const std::filesystem::path& target, bool replace);

  /// Where the results go until commit(): the temporary folder.
  const std::filesystem::path& dir() const { return m_temp; }
  const std::filesystem::path& target() const { return m_target; }
  /// Writes `text` to dir()/relative, creating the folders on the way, and starts it on its
  /// way to the disk; commit() syncs it. Throws FileError naming the file (and removes what
  /// was written of it). Safe to call from several threads at once (a batch's writers); its
  /// size and hash are kept for the manifest, so commit() does not read the file back.
  void writeFile(const std::string& relative, std::string_view text) const;

  /// Syncs, writes the manifest and swaps the folders (see above). Once only.
  void commit();
  bool committed() const { return m_committed; }

  /// The user's files and folders (relative paths) carried over from the old folder by commit().
  const std::vector<std::string>& keptFiles() const { return m_kept; }
  /// One line per leftover of an earlier, killed try that the constructor dealt with.
  const std::vector<std::string>& leftovers() const { return m_leftovers; }
  /// For an error message after a failure: what became of the target ("the earlier results in
  /// OUT are kept as they were" or "nothing was written to OUT").
  std::string failureNote() const;

 private:
  void dealWithLeftovers();
  void swapIn();

  std::filesystem::path m_target;
  std::filesystem::path m_temp;
  std::string m_program;
  bool m_targetExisted = false;
  bool m_committed = false;
  std::vector<std::string> m_kept;
  std::vector<std::string> m_leftovers;
  // size in bytes and ContentHash of each file writeFile() wrote and synced, by relative path
  mutable std::mutex m_writtenMutex;
  mutable std::map<std::string, std::pair<std::uintmax_t, std::uint64_t>> m_written;
};

}  // namespace acrl
