// readTextFile and writeTextFileAtomic.
#include "core/io/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  return names;
}

std::string readWithStream(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(TextFile, WriteAtomicStoresExactBytes) {
  test::TempDir dir("acrl-text_file");
  const std::string text = std::string("a,b\r\n1,2\n\0tail", 15);
  writeTextFileAtomic(dir / "out.csv", text);
  EXPECT_EQ(readWithStream(dir / "out.csv"), text);
}

TEST(TextFile, ReadReturnsWholeFile) {
  test::TempDir dir("acrl-text_file");
  const std::string text = "line 1\r\nline 2\nno final newline";
  {
    std::ofstream out(dir / "in.txt", std::ios::binary);
    out << text;
  }
  EXPECT_EQ(readTextFile(dir / "in.txt"), text);
}

TEST(TextFile, WriteAtomicLeavesNoPartialFile) {
  test::TempDir dir("acrl-text_file");
  writeTextFileAtomic(dir / "summary.json", "{}\n");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"summary.json"});
}

TEST(TextFile, WriteAtomicReplacesLongerContent) {
  test::TempDir dir("acrl-text_file");
  writeTextFileAtomic(dir / "f.txt", "a much longer first version of the file");
  writeTextFileAtomic(dir / "f.txt", "short");
  EXPECT_EQ(readTextFile(dir / "f.txt"), "short");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"f.txt"});
}

TEST(TextFile, WriteAtomicWritesEmptyFile) {
  test::TempDir dir("acrl-text_file");
  writeTextFileAtomic(dir / "empty.txt", "");
  EXPECT_TRUE(fs::exists(dir / "empty.txt"));
  EXPECT_EQ(fs::file_size(dir / "empty.txt"), 0u);
}

TEST(TextFile, WriteIntoMissingFolderThrowsAndLeavesNothing) {
  test::TempDir dir("acrl-text_file");
  const fs::path target = dir / "no-such-folder" / "out.txt";
  EXPECT_THROW(writeTextFileAtomic(target, "text"), FileError);
  EXPECT_FALSE(fs::exists(dir / "no-such-folder"));
  EXPECT_TRUE(namesIn(dir.path()).empty());
}

TEST(TextFile, FailedRenameRemovesPartialFileAndKeepsTarget) {
  // the target is a non-empty folder, so the final rename cannot replace it
  test::TempDir dir("acrl-text_file");
  fs::create_directory(dir / "target");
  writeTextFileAtomic(dir / "target" / "keep.txt", "kept");
  EXPECT_THROW(writeTextFileAtomic(dir / "target", "text"), FileError);
  EXPECT_TRUE(fs::is_directory(dir / "target"));
  EXPECT_EQ(readTextFile(dir / "target" / "keep.txt"), "kept");
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"target"});
}

TEST(TextFile, ReadMissingFileThrowsNamingThePath) {
  test::TempDir dir("acrl-text_file");
  const fs::path missing = dir / "missing-file.csv";
  try {
    readTextFile(missing);
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

// Disabled: fails on the current core. On Linux an ifstream opens a folder without error and
// reading it yields nothing, so readTextFile(folder) returns "" instead of throwing
// (text_file.cc, readTextFile). Enable once it checks that the path is a regular file.
TEST(TextFile, ReadOfAFolderThrowsFileError) {
  test::TempDir dir("acrl-text_file");
  EXPECT_THROW(readTextFile(dir.path()), FileError);
}

}  // namespace
}  // namespace acrl
