// The fault layer itself: a program under it can write `room` bytes into the full folder and
// no more, and writes elsewhere pass.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include "tests/faults/full_disk.h"

namespace {

// runs `sh -c script` under the layer; returns its exit status
int runShell(const QString& script, const QString& fullDir, long long room) {
  QProcess p;
  p.setProcessEnvironment(acrl::test::fullDiskEnvironment(fullDir, room));
  p.start("/bin/sh", {"-c", script});
  if (!p.waitForFinished(20000)) return -1;
  return p.exitCode();
}

TEST(FullDiskLayer, WritesUnderTheFolderFailWithNoSpaceOnceTheRoomIsUsed) {
  QTemporaryDir tmp;
  const QString full = tmp.filePath("full"), other = tmp.filePath("other");
  ASSERT_TRUE(QDir().mkpath(full) && QDir().mkpath(other));
  // 10 bytes of room: "123456789\n" fits, the next line does not
  EXPECT_EQ(runShell("printf '123456789\\n' > '" + full + "/a' && printf 'x' >> '" + full + "/a'",
                     full, 10),
            1);
  QFile a(full + "/a");
  ASSERT_TRUE(a.open(QIODevice::ReadOnly));
  EXPECT_EQ(a.readAll(), QByteArray("123456789\n"));
  // another folder is not full
  EXPECT_EQ(runShell("printf 'abcdefghijklmnop' > '" + other + "/b'", full, 0), 0);
  EXPECT_EQ(QFile(other + "/b").size(), 16);
}

TEST(FullDiskLayer, DdReportsNoSpaceLeftOnDevice) {
  QTemporaryDir tmp;
  QProcess p;
  p.setProcessEnvironment(acrl::test::fullDiskEnvironment(tmp.path(), 4096));
  p.start("/bin/dd", {"if=/dev/zero", "of=" + tmp.filePath("z"), "bs=1024", "count=8"});
  ASSERT_TRUE(p.waitForFinished(20000));
  EXPECT_NE(p.exitCode(), 0);
  EXPECT_TRUE(p.readAllStandardError().contains("No space left on device"));
  EXPECT_EQ(QFile(tmp.filePath("z")).size(), 4096);
}

}  // namespace
