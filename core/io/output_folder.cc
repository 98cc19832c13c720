#include "core/io/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/io/atomic_file_writer.h"
#include "core/io/content_hash.h"
#include "core/io/text_file.h"

namespace acrl {
namespace fs = std::filesystem;

namespace {

constexpr const char* kPartial = ".partial-";
constexpr const char* kOld = ".old-";

fs::path parentOf(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

fs::path beside(const fs::path& target, const char* kind, long pid) {
  return parentOf(target) / ("." + target.filename().string() + kind + std::to_string(pid));
}

[[noreturn]] void fail(const std::string& what, int error) {
  throw FileError(what + ": " + std::strerror(error));
}

// write(2) until all of it is written; false with errno set on a failure
bool writeAll(int fd, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Hands a file's or a folder's contents (a folder's: its names) to the disk.
void syncToDisk(const fs::path& path, bool folder) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
  if (fd < 0) fail("cannot write " + path.string(), errno);
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced && error != EINVAL && error != EROFS) fail("cannot write " + path.string(), error);
}

struct FileEntry {
  std::uintmax_t size = 0;
  std::uint64_t hash = 0;
};

// The hash a manifest's entries were made with: ContentHash's, or FNV-1a in the manifests of
// earlier versions (which name none), or one this version does not know (a later version's).
enum class HashKind { kLanes64, kFnv1a, kUnknown };

struct Manifest {
  HashKind hash = HashKind::kFnv1a;
  std::map<std::string, FileEntry> entries;
};

constexpr const char* kHashLine = "hash ";  // "hash lanes64": the manifest's own line

// The size and hash of the file as it is on the disk.
FileEntry describe(const fs::path& file, HashKind kind) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError("cannot read " + file.string());
  FileEntry e;
  ContentHash lanes;
  std::uint64_t fnv = 14695981039346656037ull;
  std::vector<char> buffer(std::size_t{1} << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    if (kind == HashKind::kFnv1a)
      fnv = fnv1a64(buffer.data(), n, fnv);
    else
      lanes.update(buffer.data(), n);
    e.size += n;
  }
  if (in.bad()) throw FileError("cannot read " + file.string());
  e.hash = kind == HashKind::kFnv1a ? fnv : lanes.digest();
  return e;
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// Every file (anything that is not a folder) under `root`, relative, the manifest left out;
// and the folders, relative.
void walk(const fs::path& root, std::vector<std::string>& files,
          std::vector<std::string>* folders) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(root).generic_string();
    if (it->symlink_status(ec).type() == fs::file_type::directory) {
      if (folders) folders->push_back(rel);
    } else if (rel != OutputFolder::kManifestName) {
      files.push_back(rel);
    }
  }
  if (ec) throw FileError("cannot read " + root.string() + ": " + ec.message());
}

std::optional<Manifest> readManifest(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / OutputFolder::kManifestName, ec)) return std::nullopt;
  Manifest m;
  std::istringstream in(readTextFile(dir / OutputFolder::kManifestName));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind(kHashLine, 0) == 0) {  // without this line: an earlier version's, FNV-1a
      const std::string name = line.substr(std::strlen(kHashLine));
      m.hash = name == ContentHash::kName ? HashKind::kLanes64
               : name == "fnv1a64"        ? HashKind::kFnv1a
                                          : HashKind::kUnknown;
      continue;
    }
    std::istringstream fields(line);
    FileEntry e;
    std::string hash, path;
    if (!(fields >> e.size >> hash) || !std::getline(fields >> std::ws, path) || path.empty())
      continue;  // a damaged line: that file counts as the user's, so it is kept
    e.hash = std::strtoull(hash.c_str(), nullptr, 16);
    m.entries[path] = e;
  }
  return m;
}

bool isUnder(const std::string& path, const std::string& folder) {
  return path.size() > folder.size() && path.compare(0, folder.size(), folder) == 0 &&
         path[folder.size()] == '/';
}

// The old folder's entries that are the user's: files the program did not write there, and
// whole folders with nothing of the program's in them, outermost only.
std::vector<std::string> userItems(const fs::path& old, const std::set<std::string>& ours,
                                   const fs::path& fresh) {
  std::vector<std::string> files, folders;
  walk(old, files, &folders);
  std::vector<std::string> items;
  const auto coveredByItem = [&items](const std::string& rel) {
    return std::any_of(items.begin(), items.end(),
                       [&rel](const std::string& i) { return isUnder(rel, i); });
  };
  std::error_code ec;
  for (const std::string& d : folders) {  // parents come before their children
    if (coveredByItem(d)) continue;
    const bool holdsOurs =
        std::any_of(ours.begin(), ours.end(), [&d](const std::string& f) { return isUnder(f, d); });
    if (!holdsOurs && !fs::exists(fs::symlink_status(fresh / d, ec))) items.push_back(d);
  }
  for (const std::string& f : files)
    if (!ours.count(f) && !coveredByItem(f)) items.push_back(f);
  return items;
}

std::set<std::string> programFiles(const fs::path& old, const fs::path& fresh) {
  std::set<std::string> ours;
  if (const std::optional<Manifest> m = readManifest(old)) {
    // a listed file the user has since changed is theirs now
    // a hash this version does not know cannot vouch for any file: all count as the user's
    if (m->hash == HashKind::kUnknown) return ours;
    std::error_code ec;
    for (const auto& [path, entry] : m->entries) {
      if (!fs::is_regular_file(fs::symlink_status(old / path, ec))) continue;
      const FileEntry now = describe(old / path, m->hash);
      if (now.size == entry.size && now.hash == entry.hash) ours.insert(path);
    }
    return ours;
  }
  // no manifest (an older version wrote it, or a person): only what the new results replace
  std::vector<std::string> oldFiles;
  walk(old, oldFiles, nullptr);
  std::error_code ec;
  for (const std::string& f : oldFiles)
    if (fs::exists(fs::symlink_status(fresh / f, ec))) ours.insert(f);
  return ours;
}

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > 5) text += " and " + std::to_string(names.size() - 5) + " more";
  return text;
}

// After `old` was renamed aside and the new folder is `target`: moves the user's items over,
// removes the program's files, and the folders left empty. Returns the items moved; what could
// not be moved stays in `old`, which is then kept.
std::vector<std::string> carryOver(const fs::path& old, const fs::path& target,
                                   const std::set<std::string>& ours,
                                   const std::vector<std::string>& items) {
  std::vector<std::string> moved;
  std::error_code ec;
  for (const std::string& item : items) {
    const fs::path to = target / item;
    if (fs::exists(fs::symlink_status(to, ec))) continue;  // the new results hold that name
    fs::create_directories(to.parent_path(), ec);
    fs::rename(old / item, to, ec);
    if (!ec) moved.push_back(item);
  }
  for (const std::string& f : ours) fs::remove(old / f, ec);
  fs::remove(old / OutputFolder::kManifestName, ec);
  std::vector<std::string> files, folders;
  walk(old, files, &folders);
  std::sort(folders.rbegin(), folders.rend());                   // children before parents
  for (const std::string& d : folders) fs::remove(old / d, ec);  // only when empty
  fs::remove(old, ec);
  return moved;
}

bool processAlive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

void OutputFolder::check(const fs::path& target, bool replace) {
  if (target.empty()) throw OutputFolderError("no output folder given");
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw OutputFolderError(target.string() + " exists and is not a folder");
  if (!replace)
    throw OutputFolderError(target.string() +
                            " already exists; choose another folder or pass --force");
}

OutputFolder::OutputFolder(fs::path target, bool replace, std::string program)
    : m_target(std::move(target)), m_program(std::move(program)) {
  // "out/" and "." name folders too: the temporary one goes beside them, in their parent
  if (m_target.filename() == "." || m_target.filename() == "..")
    m_target = fs::absolute(m_target).lexically_normal();
  while (!m_target.empty() && !m_target.has_filename() && m_target != m_target.root_path())
    m_target = m_target.parent_path();
  check(m_target, replace);
  std::error_code ec;
  fs::create_directories(parentOf(m_target), ec);
  if (ec) throw FileError("cannot create " + m_target.string() + ": " + ec.message());
  dealWithLeftovers();
  m_targetExisted = fs::exists(m_target, ec);
  m_temp = beside(m_target, kPartial, static_cast<long>(::getpid()));
  fs::remove_all(m_temp, ec);
  fs::create_directory(m_temp, ec);
  if (ec) throw FileError("cannot create " + m_temp.string() + ": " + ec.message());
}

OutputFolder::~OutputFolder() {
  if (m_committed) return;
  std::error_code ec;
  fs::remove_all(m_temp, ec);
}

std::string OutputFolder::failureNote() const {
  return m_targetExisted ? "the earlier results in " + m_target.string() + " are kept as they were"
                         : "nothing was written to " + m_target.string();
}

void OutputFolder::writeFile(const std::string& relative, std::string_view text) const {
  const fs::path file = m_temp / relative;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) throw FileError("cannot create " + file.parent_path().string() + ": " + ec.message());
  // Under its own name: the temporary folder is what is renamed into place, and only once
  // commit() has synced every file in it; a file cut short is removed here.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("cannot create " + file.string(), errno);
  bool written = writeAll(fd, text.data(), text.size());
  int error = errno;
#ifdef __linux__
  // the disk starts on it now, so that commit()'s fsync finds it (mostly) done
  if (written) ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
#endif
  if (::close(fd) != 0 && written) {
    written = false;
    error = errno;
  }
  if (!written) {
    std::remove(file.c_str());
    fail("cannot write " + file.string(), error);
  }
  const std::uint64_t hash = ContentHash::of(text);
  const std::string key = fs::path(relative).lexically_normal().generic_string();
  const std::lock_guard<std::mutex> lock(m_writtenMutex);
  m_written[key] = {text.size(), hash};
}

void OutputFolder::dealWithLeftovers() {
  const fs::path parent = parentOf(m_target);
  const std::string stem = "." + m_target.filename().string();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    const bool partial = name.rfind(stem + kPartial, 0) == 0;
    const bool old = name.rfind(stem + kOld, 0) == 0;
    if (!partial && !old) continue;
    const std::string pidText = name.substr(stem.size() + std::strlen(partial ? kPartial : kOld));
    if (pidText.empty() || pidText.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pidText.c_str(), nullptr, 10);
    if (pid == static_cast<long>(::getpid())) continue;
    if (processAlive(pid)) {
      m_leftovers.push_back(e.path().string() + " belongs to process " + pidText +
                            ", which is still running; left alone");
      continue;
    }
    std::error_code step;
    if (partial) {
      fs::remove_all(e.path(), step);
      m_leftovers.push_back("removed " + e.path().string() +
                            ", the unfinished results of an earlier try that was stopped");
    } else if (!fs::exists(m_target, step)) {
      fs::rename(e.path(), m_target, step);
      m_leftovers.push_back("put back " + m_target.string() + " from " + e.path().string() +
                            ", where an earlier try that was stopped had left it");
    } else {
      const std::set<std::string> ours = programFiles(e.path(), m_target);
      carryOver(e.path(), m_target, ours, userItems(e.path(), ours, m_target));
      m_leftovers.push_back(fs::exists(e.path(), step)
                                ? "kept " + e.path().string() +
                                      ": an earlier try was stopped while "
                                      "replacing " +
                                      m_target.string() + ", and these files are not its"
                                : "finished replacing " + m_target.string() +
                                      ", which an earlier try had begun");
    }
  }
}

void OutputFolder::commit() {
  if (m_committed) throw std::logic_error("OutputFolder::commit() called twice");
  std::vector<std::string> files, folders;
  walk(m_temp, files, &folders);
  std::sort(files.begin(), files.end());
  std::string manifest = "# " + m_program + " wrote these files (size in bytes, " +
                         ContentHash::kName +
                         " hash, path). With --force it replaces them and keeps every other "
                         "file of this folder.\n" +
                         kHashLine + ContentHash::kName + "\n";
  for (const std::string& f : files) {
    FileEntry e;
    const auto written = m_written.find(f);
    std::error_code ec;
    syncToDisk(m_temp / f, false);
    // writeFile() knows its text; a file written some other way (a figure, a hard link to a
    // shard's file) is read back here
    if (written != m_written.end() && fs::file_size(m_temp / f, ec) == written->second.first) {
      e.size = written->second.first;
      e.hash = written->second.second;
    } else {
      e = describe(m_temp / f, HashKind::kLanes64);
    }
    manifest += std::to_string(e.size) + " " + hex(e.hash) + " " + f + "\n";
  }
  AtomicFileWriter writer(m_temp / kManifestName);
  writer.write(manifest);
  writer.commit();
  for (const std::string& d : folders) syncToDisk(m_temp / d, true);
  syncToDisk(m_temp, true);
  swapIn();
  m_committed = true;
}

void OutputFolder::swapIn() {
  const fs::path parent = parentOf(m_target);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(m_target, ec))) {
    fs::rename(m_temp, m_target, ec);
    if (ec) throw FileError("cannot create " + m_target.string() + ": " + ec.message());
    syncToDisk(parent, true);
    return;
  }
  const std::set<std::string> ours = programFiles(m_target, m_temp);
  const std::vector<std::string> items = userItems(m_target, ours, m_temp);
  std::vector<std::string> clashes;
  for (const std::string& item : items)
    if (fs::exists(fs::symlink_status(m_temp / item, ec))) clashes.push_back(item);
  if (!clashes.empty())
    throw OutputFolderError(
        m_target.string() + " holds files that " + m_program +
        " did not write, where its new results have files of the same name: " + listed(clashes) +
        ". Move them away and run again; " + m_target.string() + " was not changed");

  const fs::path aside = beside(m_target, kOld, static_cast<long>(::getpid()));
  fs::rename(m_target, aside, ec);
  if (ec) throw FileError("cannot replace " + m_target.string() + ": " + ec.message());
  fs::rename(m_temp, m_target, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, m_target, back);
    throw FileError("cannot replace " + m_target.string() + ": " + ec.message());
  }
  syncToDisk(parent, true);
  m_kept = carryOver(aside, m_target, ours, items);
  if (fs::exists(aside, ec))
    m_leftovers.push_back("kept " + aside.string() + ": files of the earlier " + m_target.string() +
                          " that could not be moved over or removed");
  syncToDisk(m_target, true);
  syncToDisk(parent, true);
}

}  // namespace acrl
