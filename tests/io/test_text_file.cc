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
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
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

// ---- what the readers share

// No byte of a message may be a control byte or a byte of binary junk: a terminal would act on it.
bool allPrintableAscii(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) return false;
  return true;
}

TEST(TextReaders, ByteOrderMarkIsDroppedOnlyAtTheStart) {
  EXPECT_EQ(withoutByteOrderMark("\xEF\xBB\xBFsteps=3"), "steps=3");
  EXPECT_EQ(withoutByteOrderMark("steps=3"), "steps=3");
  EXPECT_EQ(withoutByteOrderMark("a\xEF\xBB\xBF"), "a\xEF\xBB\xBF");
  EXPECT_EQ(withoutByteOrderMark("\xEF\xBB"), "\xEF\xBB");  // half a mark is text
}

TEST(TextReaders, QuotedForMessageEscapesEveryByteATerminalMightActOn) {
  EXPECT_EQ(quotedForMessage("steps"), "\"steps\"");
  EXPECT_EQ(quotedForMessage("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(quotedForMessage(std::string("\x1B[2J\x00\xFF", 6)), "\"\\x1B[2J\\x00\\xFF\"");
  EXPECT_EQ(quotedForMessage("\xEF\xBB\xBFsteps"), "\"\\xEF\\xBB\\xBFsteps\"");
  std::string junk;
  for (int i = 0; i < 256; ++i) junk += static_cast<char>(i);
  EXPECT_TRUE(allPrintableAscii(quotedForMessage(junk, 1000)));
}

TEST(TextReaders, QuotedForMessageCutsALongTextAndSaysHowLong) {
  const std::string shown = quotedForMessage(std::string(100000, 'x'));
  EXPECT_EQ(shown, "\"" + std::string(kMaxEchoedBytes, 'x') + "\"... (100000 bytes)");
}

TEST(TextReaders, PositionCountsLinesAndBytesFromOne) {
  const std::string text = "ab\ncd\r\nef";
  EXPECT_EQ(textPositionOf(text, 0).line, 1);
  EXPECT_EQ(textPositionOf(text, 0).column, 1);
  EXPECT_EQ(textPositionOf(text, 4).line, 2);
  EXPECT_EQ(textPositionOf(text, 4).column, 2);
  EXPECT_EQ(textPositionOf(text, 7).line, 3);
  EXPECT_EQ(textPositionOf(text, 7).column, 1);
  EXPECT_EQ(textPositionOf(text, 999).line, 3);  // clamped to the end
}

TEST(TextReaders, LocationNamesFileLineAndColumn) {
  EXPECT_EQ(textLocation("p.txt", 3, 7), "p.txt line 3, column 7: ");
  EXPECT_EQ(textLocation("p.txt", 3), "p.txt line 3: ");
  EXPECT_EQ(textLocation("p.txt", 0), "p.txt: ");
  EXPECT_EQ(textLocation("", 2, 1), "line 2, column 1: ");
}

}  // namespace
}  // namespace acrl
