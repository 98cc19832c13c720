// OutputFolder: a results folder replaced whole or not at all, the user's files kept.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/atomic_file_writer.h"
#include "core/io/content_hash.h"
#include "core/io/output_folder.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

// Every entry under `dir` (files and folders), relative, sorted.
std::vector<std::string> entriesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(e.path().lexically_relative(dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

// The names in `dir` itself.
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A process id that is certainly not running: a child that has exited and been reaped.
long deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return static_cast<long>(child);
}

void writeResults(const fs::path& target, bool replace, const std::vector<std::string>& files) {
  OutputFolder out(target, replace, "acrl-test");
  for (const std::string& f : files) out.writeFile(f, "new " + f + "\n");
  out.commit();
}

TEST(OutputFolder, TheFolderAppearsOnlyOnCommitWithAManifest) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  {
    OutputFolder out(target, false, "acrl-test");
    out.writeFile("summary.txt", "hello\n");
    out.writeFile("runs/a.csv", "a\n");
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(out.dir().parent_path(), dir.path());
    EXPECT_EQ(out.dir().filename().string(), ".out.partial-" + std::to_string(::getpid()));
    out.commit();
  }
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out"});
  EXPECT_EQ(entriesUnder(target),
            (std::vector<std::string>{".acrl-manifest", "runs", "runs/a.csv", "summary.txt"}));
  const std::string manifest = readTextFile(target / OutputFolder::kManifestName);
  EXPECT_NE(manifest.find("6 "), std::string::npos) << manifest;  // summary.txt's size
  EXPECT_NE(manifest.find(" runs/a.csv\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find(" summary.txt\n"), std::string::npos) << manifest;
}

TEST(OutputFolder, TheManifestListsWhatIsOnTheDiskForEveryWayOfWriting) {
  // writeFile's files are listed from their text, the others read back from the disk: both
  // with the size and ContentHash of the bytes that are there, under a line naming the hash
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  OutputFolder out(target, false, "acrl-test");
  out.writeFile("runs/a.csv", "ab\n");
  out.writeFile("b.txt", "first text\n");
  writeTextFileAtomic(out.dir() / "b.txt", "rewritten afterwards, longer\n");  // not by writeFile
  writeTextFileAtomic(out.dir() / "c.txt", std::string(70000, 'c'));           // more than one read
  out.commit();
  const std::string manifest = readTextFile(target / OutputFolder::kManifestName);
  EXPECT_EQ(manifest.find("# acrl-test wrote these files (size in bytes, lanes64 hash, path)."), 0u)
      << manifest;
  EXPECT_NE(manifest.find("\nhash lanes64\n"), std::string::npos) << manifest;
  for (const std::string name : {"runs/a.csv", "b.txt", "c.txt"}) {
    const std::string bytes = readTextFile(target / name);
    char line[128];
    std::snprintf(line, sizeof line, "\n%zu %016llx %s\n", bytes.size(),
                  static_cast<unsigned long long>(ContentHash::of(bytes)), name.c_str());
    EXPECT_NE(manifest.find(line), std::string::npos) << line << manifest;
  }
  // the value a separate script of ContentHash's definition gives for "ab\n"
  EXPECT_NE(manifest.find("\n3 252c4202997b08d3 runs/a.csv\n"), std::string::npos) << manifest;
}

// A manifest as the versions before ContentHash wrote it: no "hash" line, FNV-1a 64 hashes.
void writeFnvManifest(const fs::path& target, const std::vector<std::string>& files) {
  std::string manifest =
      "# acrl-test wrote these files (size in bytes, FNV-1a 64 hash, path). With --force it "
      "replaces them and keeps every other file of this folder.\n";
  for (const std::string& f : files) {
    const std::string bytes = "old " + f + "\n";
    writeTextFileAtomic(target / f, bytes);
    char line[128];
    std::snprintf(line, sizeof line, "%zu %016llx %s\n", bytes.size(),
                  static_cast<unsigned long long>(fnv1a64(bytes.data(), bytes.size())), f.c_str());
    manifest += line;
  }
  writeTextFileAtomic(target / OutputFolder::kManifestName, manifest);
}

TEST(OutputFolder, AnEarlierVersionsFnvManifestIsStillHonoured) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  fs::create_directories(target / "runs");
  writeFnvManifest(target, {"summary.txt", "runs/a.csv", "runs/b.csv", "edited.txt"});
  // FNV-1a 64 of "old summary.txt\n", worked out with a separate script
  EXPECT_NE(readTextFile(target / OutputFolder::kManifestName)
                .find("\n16 " + std::string("7337720e0931a226") + " summary.txt\n"),
            std::string::npos);
  writeTextFileAtomic(target / "edited.txt", "changed by the user since");
  writeTextFileAtomic(target / "notes.txt", "my notes");

  writeResults(target, true, {"summary.txt", "runs/a.csv"});
  // the files the old manifest vouches for are replaced or removed; the rest are the user's
  EXPECT_EQ(entriesUnder(target),
            (std::vector<std::string>{".acrl-manifest", "edited.txt", "notes.txt", "runs",
                                      "runs/a.csv", "summary.txt"}));
  EXPECT_EQ(readTextFile(target / "summary.txt"), "new summary.txt\n");
  EXPECT_EQ(readTextFile(target / "edited.txt"), "changed by the user since");
  // and the new manifest is ContentHash's
  EXPECT_NE(readTextFile(target / OutputFolder::kManifestName).find("\nhash lanes64\n"),
            std::string::npos);
}

TEST(OutputFolder, AFileAnFnvManifestListsButTheUserChangedBlocksTheSwap) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  fs::create_directories(target);
  writeFnvManifest(target, {"summary.txt"});
  writeTextFileAtomic(target / "summary.txt", "edited by hand");
  EXPECT_THROW(writeResults(target, true, {"summary.txt"}), OutputFolderError);
  EXPECT_EQ(readTextFile(target / "summary.txt"), "edited by hand");
}

TEST(OutputFolder, AManifestOfAnUnknownHashVouchesForNoFile) {
  // a later version's manifest: its hashes cannot be checked, so no file is taken for ours
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  fs::create_directories(target);
  writeTextFileAtomic(target / "summary.txt", "old summary.txt\n");
  writeTextFileAtomic(target / OutputFolder::kManifestName,
                      "# a later version\nhash sha3-256\n16 7337720e0931a226 summary.txt\n");
  EXPECT_THROW(writeResults(target, true, {"summary.txt"}), OutputFolderError);
  EXPECT_EQ(readTextFile(target / "summary.txt"), "old summary.txt\n");
}

TEST(OutputFolder, AnExistingFolderIsRefusedWithoutReplaceAndLeftAlone) {
  test::TempDir dir("acrl-outfolder");
  fs::create_directory(dir / "out");
  writeTextFileAtomic(dir / "out" / "mine.txt", "mine");
  EXPECT_THROW(OutputFolder(dir / "out", false, "acrl-test"), OutputFolderError);
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out"});
  EXPECT_EQ(readTextFile(dir / "out" / "mine.txt"), "mine");
  writeTextFileAtomic(dir / "plain", "x");
  EXPECT_THROW(OutputFolder(dir / "plain", true, "acrl-test"), OutputFolderError);
}

TEST(OutputFolder, NotCommittedLeavesTheOldFolderAndNoTemporaryOne) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  writeResults(target, false, {"a.txt"});
  {
    OutputFolder out(target, true, "acrl-test");
    out.writeFile("a.txt", "half");
    EXPECT_EQ(out.failureNote(),
              "the earlier results in " + target.string() + " are kept as they were");
  }  // a failure before commit()
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out"});
  EXPECT_EQ(readTextFile(target / "a.txt"), "new a.txt\n");
}

TEST(OutputFolder, ReplacingRemovesOnlyTheListedFilesAndCarriesTheUsersOver) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  writeResults(target, false, {"summary.txt", "runs/a.csv", "runs/b.csv"});
  writeTextFileAtomic(target / "notes.txt", "my notes");
  writeTextFileAtomic(target / "runs" / "mine.csv", "my run");
  fs::create_directories(target / "mine" / "deep");
  writeTextFileAtomic(target / "mine" / "deep" / "x.txt", "deep");

  OutputFolder out(target, true, "acrl-test");
  out.writeFile("summary.txt", "second\n");
  out.writeFile("runs/a.csv", "second a\n");
  out.commit();
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out"});  // nothing left beside it
  EXPECT_EQ(entriesUnder(target),
            (std::vector<std::string>{".acrl-manifest", "mine", "mine/deep", "mine/deep/x.txt",
                                      "notes.txt", "runs", "runs/a.csv", "runs/mine.csv",
                                      "summary.txt"}));
  EXPECT_EQ(readTextFile(target / "summary.txt"), "second\n");
  EXPECT_EQ(readTextFile(target / "notes.txt"), "my notes");
  EXPECT_EQ(readTextFile(target / "runs" / "mine.csv"), "my run");
  EXPECT_EQ(readTextFile(target / "mine" / "deep" / "x.txt"), "deep");
  std::vector<std::string> kept = out.keptFiles();
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<std::string>{"mine", "notes.txt", "runs/mine.csv"}));
  // the new manifest lists the program's files only
  const std::string manifest = readTextFile(target / OutputFolder::kManifestName);
  EXPECT_EQ(manifest.find("notes.txt"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("runs/b.csv"), std::string::npos) << manifest;
}

TEST(OutputFolder, AFolderWithoutManifestLosesOnlyTheFilesTheNewResultsReplace) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  fs::create_directories(target / "runs");
  writeTextFileAtomic(target / "summary.txt", "old");
  writeTextFileAtomic(target / "runs" / "stale.csv", "stale");
  writeResults(target, true, {"summary.txt"});
  EXPECT_EQ(readTextFile(target / "summary.txt"), "new summary.txt\n");
  EXPECT_EQ(readTextFile(target / "runs" / "stale.csv"), "stale");
}

TEST(OutputFolder, AProgramFileTheUserChangedIsTheirsAndBlocksTheSwap) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  writeResults(target, false, {"summary.txt"});
  writeTextFileAtomic(target / "summary.txt", "edited by hand");
  OutputFolder out(target, true, "acrl-test");
  out.writeFile("summary.txt", "second\n");
  try {
    out.commit();
    FAIL() << "committed over the user's edit";
  } catch (const OutputFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("was not changed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readTextFile(target / "summary.txt"), "edited by hand");
}

TEST(OutputFolder, TheUnfinishedFolderOfAKilledTryIsRemovedNextTime) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  writeResults(target, false, {"a.txt"});
  const fs::path leftover = dir / (".out.partial-" + std::to_string(deadPid()));
  fs::create_directories(leftover / "runs");
  writeTextFileAtomic(leftover / "runs" / "half.csv", "half");
  OutputFolder out(target, true, "acrl-test");
  EXPECT_FALSE(fs::exists(leftover));
  ASSERT_EQ(out.leftovers().size(), 1u);
  EXPECT_NE(out.leftovers()[0].find(leftover.string()), std::string::npos) << out.leftovers()[0];
  EXPECT_EQ(readTextFile(target / "a.txt"), "new a.txt\n");
}

TEST(OutputFolder, AFolderSetAsideByAKilledSwapIsPutBack) {
  test::TempDir dir("acrl-outfolder");
  const fs::path target = dir / "out";
  writeResults(target, false, {"a.txt"});
  writeTextFileAtomic(target / "notes.txt", "mine");
  const fs::path aside = dir / (".out.old-" + std::to_string(deadPid()));
  fs::rename(target, aside);  // killed between the two renames
  OutputFolder out(target, true, "acrl-test");
  EXPECT_FALSE(fs::exists(aside));
  EXPECT_EQ(readTextFile(target / "a.txt"), "new a.txt\n");
  EXPECT_EQ(readTextFile(target / "notes.txt"), "mine");
}

TEST(OutputFolder, AFolderOfARunningProcessIsLeftAlone) {
  test::TempDir dir("acrl-outfolder");
  const fs::path other = dir / ".out.partial-1";  // init: always running
  fs::create_directory(other);
  OutputFolder out(dir / "out", false, "acrl-test");
  EXPECT_TRUE(fs::exists(other));
  ASSERT_EQ(out.leftovers().size(), 1u);
  EXPECT_NE(out.leftovers()[0].find("still running"), std::string::npos);
}

TEST(OutputFolder, ATrailingSlashNamesTheSameFolder) {
  test::TempDir dir("acrl-outfolder");
  writeResults(dir.path() / "out/", false, {"a.txt"});
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out"});
  writeResults(dir.path() / "out/", true, {"b.txt"});
  EXPECT_EQ(namesIn(dir / "out"), (std::vector<std::string>{".acrl-manifest", "b.txt"}));
}

// Figures: Qt writes them under a temporary name; only a whole file is renamed into place.
TEST(CommitWrittenFile, AFileCutShortIsRemovedAndTheOldOneKept) {
  test::TempDir dir("acrl-outfolder");
  writeTextFileAtomic(dir / "fig.pdf", "old %%EOF\n");
  writeTextFileAtomic(dir / "fig.partial.pdf", "%PDF-1.4 and then the disk was full");
  try {
    AtomicFileWriter::commitWrittenFile(dir / "fig.partial.pdf", dir / "fig.pdf", "%%EOF");
    FAIL() << "a cut-short file was committed";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "fig.pdf").string()), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readTextFile(dir / "fig.pdf"), "old %%EOF\n");
  EXPECT_FALSE(fs::exists(dir / "fig.partial.pdf"));

  writeTextFileAtomic(dir / "fig.partial.pdf", "%PDF-1.4 whole\n%%EOF\n");
  AtomicFileWriter::commitWrittenFile(dir / "fig.partial.pdf", dir / "fig.pdf", "%%EOF");
  EXPECT_EQ(readTextFile(dir / "fig.pdf"), "%PDF-1.4 whole\n%%EOF\n");
  EXPECT_FALSE(fs::exists(dir / "fig.partial.pdf"));
}

}  // namespace
}  // namespace acrl
