// The fault suite's full disk for the commands that write output folders: batch, merge,
// export and report, into a new folder and with --force over an earlier one. Under the fault
// layer (tests/faults/full_disk.cc) the disk fills part-way through; each test asserts that the
// earlier results survive whole (every file, byte for byte, and nothing beside them), that the
// user is told which file failed and what was kept, and the exit status.
#include <gtest/gtest.h>

#include <QProcess>
#include <QStringList>
#include <filesystem>
#include <map>
#include <string>

#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "tests/analysis/synthetic_study.h"
#include "tests/faults/full_disk.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {
namespace fs = std::filesystem;

// Every file under `dir`, relative, with its bytes: what "unchanged" is checked against.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[e.path().lexically_relative(dir).generic_string()] = readTextFile(e.path());
  return files;
}

struct Outcome {
  int code = -1;
  std::string err;
};

class CliFullDisk : public ::testing::Test {
 protected:
  CliFullDisk() { fs::create_directory(full()); }
  fs::path full() const { return m_dir / "full"; }  // the folder whose disk fills
  std::string at(const std::string& name) const { return (full() / name).string(); }

  // acrl-cli ARGS; under the fault layer with `room` bytes left in full() unless room < 0
  Outcome cli(const QStringList& args, long long room = -1) const {
    QProcess p;
    if (room >= 0) {
      QProcessEnvironment env = test::fullDiskEnvironment(q(full().string()), room);
      // a sanitized build: the preloaded layer comes before the sanitizer's runtime
      const QString asan = env.value("ASAN_OPTIONS");
      env.insert("ASAN_OPTIONS", (asan.isEmpty() ? "" : asan + ":") + "verify_asan_link_order=0");
      p.setProcessEnvironment(env);
    }
    p.start(ACRL_CLI_PATH, args);
    Outcome o;
    if (!p.waitForFinished(120000)) return o;
    o.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    o.err = p.readAllStandardError().toStdString();
    return o;
  }
  static QString q(const std::string& s) { return QString::fromStdString(s); }
  static QStringList tinyBatch(const std::string& out, int runs) {
    return {"batch",   "--conditions", "simC,simCF", "--runs",           QString::number(runs),
            "--steps", "900",          "--set",      "maeTailSteps=400", "--out",
            q(out)};
  }
  // The synthetic study (tests/analysis/synthetic_study.h), outside the full folder.
  std::string makeStudy() const {
    const std::string file = (m_dir / "study.sqlite").string();
    store::StudyDatabase db(file);
    test::createSyntheticStudy(db);
    return file;
  }

  test::TempDir m_dir{"acrl-cli-full-disk"};
};

bool says(const Outcome& o, const std::string& text) {
  return o.err.find(text) != std::string::npos;
}

TEST_F(CliFullDisk, BatchForceKeepsTheEarlierResultsWhole) {
  ASSERT_EQ(cli(tinyBatch(at("out"), 3)).code, 0);
  const auto before = snapshot(full());
  QStringList args = tinyBatch(at("out"), 2);
  args << "--force";
  const Outcome o = cli(args, 100000);  // room for less than one run's CSV
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "No space left on device")) << o.err;
  EXPECT_TRUE(says(o, "cannot write " + at(".out.partial-"))) << o.err;  // which file
  EXPECT_TRUE(says(o, "the earlier results in " + at("out") + " are kept as they were")) << o.err;
  EXPECT_TRUE(snapshot(full()) == before)
      << "the full folder changed";  // every file as it was, nothing beside it
}

TEST_F(CliFullDisk, BatchIntoANewFolderLeavesNothing) {
  const Outcome o = cli(tinyBatch(at("out"), 2), 300000);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "No space left on device")) << o.err;
  EXPECT_TRUE(says(o, "nothing was written to " + at("out"))) << o.err;
  EXPECT_TRUE(fs::is_empty(full()));
}

TEST_F(CliFullDisk, BatchForceWithManyWorkersKeepsTheEarlierResultsWhole) {
  // --jobs 4: with a worker on every core (or more), each writes its own runs' files, so the
  // disk fills in a worker rather than in the writer thread
  ASSERT_EQ(cli(tinyBatch(at("out"), 3)).code, 0);
  const auto before = snapshot(full());
  QStringList args = tinyBatch(at("out"), 4);
  args << "--force"
       << "--jobs"
       << "4";
  const Outcome o = cli(args, 400000);  // room for a few runs' CSVs, not for 8
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "No space left on device")) << o.err;
  EXPECT_TRUE(says(o, "the earlier results in " + at("out") + " are kept as they were")) << o.err;
  EXPECT_TRUE(snapshot(full()) == before) << "the full folder changed";
}

TEST_F(CliFullDisk, MergeForceKeepsTheEarlierResultsWhole) {
  const fs::path shards = m_dir / "shards";
  for (const char* shard : {"1/2", "2/2"}) {
    QStringList args = tinyBatch((shards / (std::string("s") + shard[0])).string(), 2);
    args << "--shard" << shard;
    ASSERT_EQ(cli(args).code, 0);
  }
  const QStringList merge = {"merge", "--out", q(at("m")), q((shards / "s1").string()),
                             q((shards / "s2").string())};
  ASSERT_EQ(cli(merge).code, 0);
  const auto before = snapshot(full());
  QStringList again = merge;
  again << "--force";
  const Outcome o = cli(again, 200);  // the run CSVs are links; runs.csv does not fit
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "No space left on device")) << o.err;
  EXPECT_TRUE(says(o, "the earlier results in " + at("m") + " are kept as they were")) << o.err;
  EXPECT_TRUE(snapshot(full()) == before) << "the full folder changed";
}

TEST_F(CliFullDisk, ExportForceKeepsTheEarlierExportWhole) {
  const std::string db = makeStudy();
  const QStringList args = {"export", "--db", q(db), "--out", q(at("e")), "--force"};
  ASSERT_EQ(cli(args).code, 0);
  const auto before = snapshot(full());
  const Outcome o = cli(args, 2000);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "No space left on device")) << o.err;
  EXPECT_TRUE(says(o, at(".e.partial-"))) << o.err;  // names the file
  EXPECT_TRUE(says(o, "the earlier results in " + at("e") + " are kept as they were")) << o.err;
  EXPECT_TRUE(snapshot(full()) == before) << "the full folder changed";
}

TEST_F(CliFullDisk, ReportForceKeepsTheEarlierReportWholeAndNamesTheFigure) {
  const std::string db = makeStudy();
  const QStringList args = {"report", "--db", q(db), "--out", q(at("r")), "--force"};
  ASSERT_EQ(cli(args).code, 0);
  const auto before = snapshot(full());
  const Outcome o = cli(args, 100000);  // part of the first figures
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "cannot write " + at(".r.partial-"))) << o.err;
  EXPECT_TRUE(says(o, "/fig1_mae_over_time.p")) << o.err;  // the figure that did not fit
  EXPECT_TRUE(says(o, "the earlier results in " + at("r") + " are kept as they were")) << o.err;
  EXPECT_TRUE(snapshot(full()) == before)
      << "the full folder changed";  // no cut-short PNG or PDF under any name
}

TEST_F(CliFullDisk, AReportIntoANewFolderLeavesNothing) {
  const std::string db = makeStudy();
  const Outcome o = cli({"report", "--db", q(db), "--out", q(at("r"))}, 500000);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(says(o, "nothing was written to " + at("r"))) << o.err;
  EXPECT_TRUE(fs::is_empty(full()));
}

}  // namespace
}  // namespace acrl
