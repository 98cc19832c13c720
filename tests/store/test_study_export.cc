// The study export: the files and their headers, values computed by hand from a synthetic
// study, the privacy guarantee (no name from the consent store reaches an export or the study
// database), and the refusal to overwrite without force.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/store/consent_store.h"
#include "core/store/study_database.h"
#include "core/store/study_export.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "tests/io/temp_dir.h"

namespace acrl::store {
namespace {

namespace fs = std::filesystem;

// The documented columns of every file (README.md, "Exporting a study"), written out here rather
// than taken from the exporter.
const std::map<std::string, std::vector<std::string>>& documentedHeaders() {
  static const std::map<std::string, std::vector<std::string>> headers = {
      {"runs.csv",
       {"run_id",
        "study",
        "participant",
        "kind",
        "condition",
        "order_position",
        "seed",
        "status",
        "status_reason",
        "started_utc",
        "ended_utc",
        "steps_planned",
        "steps_logged",
        "arm",
        "emg_source",
        "feedback_source",
        "device_firmware",
        "device_battery_percent",
        "parameters_version",
        "software_version"}},
      {"summary.csv",
       {"run_id", "participant", "condition", "order_position", "kind", "status", "steps",
        "mae_last5000_rad", "mae_tail_steps", "mae_first1000_rad", "emg_error", "feedback_count",
        "presses_reward", "presses_punish", "presses_refused", "convergence_step"}},
      {"steps.csv", {"run_id",       "participant",  "condition",    "step",       "time_s",
                     "target_rad",   "learner_rad",  "error_rad",    "emg",        "ideal_emg",
                     "action",       "mu",           "sigma",        "reward_mdp", "presses",
                     "press_count",  "reward_human", "reward_total", "delta",      "emg_stale",
                     "reward_count", "punish_count", "refused_count"}},
      {"presses.csv",
       {"run_id", "participant", "condition", "value", "press_time_s", "applied_step",
        "applied_time_s", "simulated"}},
      {"notes.csv",
       {"run_id", "participant", "condition", "step", "elapsed_s", "created_utc", "note"}},
      {"calibrations.csv", {"run_id", "participant", "condition", "created_utc", "calibration"}},
      {"participants.csv",
       {"participant", "study", "enrol_index", "condition_order", "status", "enrolled_utc",
        "comments", "note"}},
      {"emg.csv",
       {"run_id", "participant", "sample_index", "ch0", "ch1", "ch2", "ch3", "ch4", "ch5", "ch6",
        "ch7"}},
      {"studies.csv",
       {"study_id", "name", "seed", "created_utc", "locked_utc", "parameters_version"}},
      {"study_parameters.csv", {"study", "version", "created_utc", "parameters"}},
  };
  return headers;
}

const char* const kNames[] = {"Zebedee Quokkafeather", "Ottoline Marchbanks",
                              "Ignatius Wobblethorpe"};
const char* const kComments = "Fine, but \"tiring\" — zweite Zeile:\nmüde";

// |error| of run 0 (6000 steps, parameters version 1, tail 5000): 1 over the first 1000 steps,
// then 0.25 and 0.75 in turn, so the last 5000 average 0.5 and the first 1000 average 1.
double run0Error(int i) { return i < 1000 ? 1.0 : (i % 2 == 0 ? 0.25 : -0.75); }
// run 1 (2000 steps, version 2 with a tail of 1000): 0.375 for 500 steps, then 0.125
double run1Error(int i) { return i < 500 ? 0.375 : 0.125; }
// the run outside the study (1000 steps, shorter than the tail of 5000): 0.5 for 200 steps, then
// 0.0625. Its trailing 800-step window holds k steps of 0.5 and averages (50 + 0.4375 k) / 800,
// below twice the 0.05 rad threshold for k <= 68: the last window that fails ends at step 930,
// so the convergence step is 931.
double outsideError(int i) { return i < 200 ? 0.5 : -0.0625; }

std::vector<StepRecord> records(int n, double (*error)(int), double emg, double idealEmg) {
  std::vector<StepRecord> out;
  for (int i = 0; i < n; ++i) {
    StepRecord r;
    r.step = i;
    r.timeS = 0.03 * i;
    r.errorRad = error(i);
    r.learnerRad = r.errorRad;
    r.emg = emg;
    r.idealEmg = idealEmg;
    r.sigma = 1.0;
    out.push_back(r);
  }
  return out;
}

RunInfo live() {
  RunInfo info;
  info.softwareVersion = "test";
  info.arm = "kinematic";
  info.emgSource = "simulated";
  info.feedbackSource = "participant";
  info.stepsPlanned = 6000;
  return info;
}

std::string joined(const std::vector<std::string>& header) {
  std::string line;
  for (const std::string& c : header) line += (line.empty() ? "" : ",") + c;
  return line;
}

// A file's bytes, with its SQLite write-ahead log if there is one.
std::string bytesOf(const fs::path& path) {
  std::string text = fs::exists(path) ? readTextFile(path) : std::string();
  const fs::path wal = path.string() + "-wal";
  if (fs::exists(wal)) text += readTextFile(wal);
  return text;
}

double number(const std::string& field) {
  const auto v = parseDouble(field);
  EXPECT_TRUE(v.has_value()) << "not a number: \"" << field << "\"";
  return v.value_or(-1.0);
}

// A parsed export file, its rows addressable by column name.
struct Table {
  CsvTable csv;
  const std::string& at(std::size_t row, const std::string& column) const {
    return csv.rows.at(row).at(csv.column(column, "test"));
  }
  // the row whose `column` is `value`
  std::size_t find(const std::string& column, const std::string& value) const {
    for (std::size_t i = 0; i < csv.rows.size(); ++i)
      if (at(i, column) == value) return i;
    ADD_FAILURE() << "no row with " << column << " = " << value;
    return 0;
  }
};

class StudyExportTest : public ::testing::Test {
 protected:
  void SetUp() override { build(dbPath(), true); }

  // The synthetic study in a fresh database at `path`, with or without raw EMG.
  void build(const fs::path& path, bool withEmg) {
    m_db = std::make_unique<StudyDatabase>(path.string());
    m_participants.clear();
    Parameters v1;
    m_study = m_db->createStudy("Export study", 2017, v1.toJson().dump(), "consent:default");
    for (int i = 0; i < 3; ++i) m_participants.push_back(m_db->enrolParticipant(m_study));
    m_db->setParticipantComments(m_participants[0].id, kComments);

    m_run0 = m_db->startParticipantRun(m_participants[0].id, 0, live());
    std::vector<StepRecord> steps0 = records(6000, run0Error, 0.5, 0.25);
    for (int step : {10, 20, 30}) steps0[static_cast<std::size_t>(step)].pressCount = 1;
    // a spent feedback budget refused one press at step 40 and two at step 41
    steps0[40].refusedCount = 1;
    steps0[41].refusedCount = 2;
    const std::vector<PressEvent> presses = {
        {1.0, 0.29, 10, false, 0.3}, {1.0, 0.59, 20, false, 0.6}, {-0.5, 0.89, 30, true, 0.9}};
    std::vector<EmgRow> emg(3);
    for (std::size_t i = 0; i < emg.size(); ++i) {
      emg[i].sampleIndex = static_cast<std::int64_t>(i);
      emg[i].channels = {-128, 127, 0, 1, 2, 3, 4, static_cast<std::int8_t>(-static_cast<int>(i))};
    }
    m_db->append(m_run0, steps0, presses, withEmg ? emg : std::vector<EmgRow>{});
    m_db->finishRun(m_run0, store::RunStatus::kComplete);

    // the study is locked now: a change of parameters is version 2, which run 1 then uses
    Parameters v2;
    v2.maeTailSteps = 1000;
    EXPECT_EQ(m_db->setStudyParameters(m_study, v2.toJson().dump()), 2);
    m_run1 = m_db->startParticipantRun(m_participants[1].id, 0, live());
    m_db->append(m_run1, records(2000, run1Error, 0.0, 0.0), {}, {});
    m_db->addNote(m_run1, "paused: no EMG for 0.12 s", 1200);
    m_db->addNote(m_run1, "resumed", 1200);
    m_db->addNote(m_run1, "participant, \"tired\"");  // no step: a note on the whole run
    m_db->finishRun(m_run1, store::RunStatus::kAborted, "participant tired");

    RunInfo outside = live();
    outside.condition = "simCF";
    outside.kind = store::RunKind::kSimulated;
    outside.parametersJson = v1.toJson().dump();
    m_outside = m_db->createRun(outside);
    m_db->append(m_outside, records(1000, outsideError, 0.0, 0.0), {}, {});
    m_db->finishRun(m_outside, store::RunStatus::kComplete);
  }

  fs::path dbPath() const { return m_dir / "study.sqlite"; }
  fs::path out() const { return m_dir / "export"; }
  Table read(const std::string& file) const { return Table{readCsvFile(out() / file)}; }

  test::TempDir m_dir{"acrl-export"};
  std::unique_ptr<StudyDatabase> m_db;
  std::int64_t m_study = 0;
  std::vector<ParticipantRow> m_participants;
  std::int64_t m_run0 = 0, m_run1 = 0, m_outside = 0;
};

TEST_F(StudyExportTest, EveryFileHasItsDocumentedHeader) {
  const ExportSummary summary = exportStudy(*m_db, 0, out(), false);
  EXPECT_EQ(summary.files.size(), documentedHeaders().size());
  for (const auto& [file, header] : documentedHeaders()) {
    ASSERT_TRUE(fs::exists(out() / file)) << file;
    EXPECT_EQ(read(file).csv.header, header) << file;
    EXPECT_NE(std::find(summary.files.begin(), summary.files.end(), file), summary.files.end());
  }
}

TEST_F(StudyExportTest, TheColumnDocumentationNamesEveryFileAndColumn) {
  const std::string docs = readTextFile(fs::path(ACRL_SOURCE_DIR) / "README.md");
  for (const auto& [file, header] : documentedHeaders()) {
    EXPECT_NE(docs.find("`" + file + "`"), std::string::npos) << file;
    for (const std::string& column : header)
      EXPECT_NE(docs.find("`" + column + "`"), std::string::npos) << file << ": " << column;
  }
}

TEST_F(StudyExportTest, OneStudyHasNineRunsPlannedOnesIncluded) {
  const ExportSummary summary = exportStudy(*m_db, m_study, out(), false);
  const Table runs = read("runs.csv");
  ASSERT_EQ(runs.csv.rows.size(), 9u);  // three participants, three conditions each
  EXPECT_EQ(summary.runs, 9);
  int planned = 0;
  for (std::size_t i = 0; i < runs.csv.rows.size(); ++i) {
    EXPECT_EQ(runs.at(i, "study"), "Export study");
    if (runs.at(i, "status") != "planned") continue;
    ++planned;
    EXPECT_EQ(runs.at(i, "started_utc"), "");
    EXPECT_EQ(runs.at(i, "steps_logged"), "0");
  }
  EXPECT_EQ(planned, 7);
  const std::size_t r1 = runs.find("run_id", std::to_string(m_run1));
  EXPECT_EQ(runs.at(r1, "status"), "aborted");
  EXPECT_EQ(runs.at(r1, "status_reason"), "participant tired");
  EXPECT_EQ(runs.at(r1, "parameters_version"), "2");
  EXPECT_EQ(runs.at(r1, "participant"), m_participants[1].code);
  EXPECT_EQ(runs.at(r1, "steps_logged"), "2000");
  EXPECT_EQ(runs.at(r1, "order_position"), "0");
  EXPECT_EQ(runs.at(r1, "device_battery_percent"), "");  // no Myo: a missing value
}

TEST_F(StudyExportTest, RowCountsOfOneStudy) {
  exportStudy(*m_db, m_study, out(), false);
  EXPECT_EQ(read("summary.csv").csv.rows.size(), 2u);
  EXPECT_EQ(read("steps.csv").csv.rows.size(), 8000u);
  EXPECT_EQ(read("presses.csv").csv.rows.size(), 3u);
  EXPECT_EQ(read("participants.csv").csv.rows.size(), 3u);
  EXPECT_EQ(read("emg.csv").csv.rows.size(), 3u);
  EXPECT_EQ(read("studies.csv").csv.rows.size(), 1u);
  EXPECT_EQ(read("study_parameters.csv").csv.rows.size(), 2u);
}

// Item H-11: every pause and resume is in the export with its run, participant, step and reason.
TEST_F(StudyExportTest, NotesCarryThePausesWithTheirStepAndReason) {
  const ExportSummary summary = exportStudy(*m_db, m_study, out(), false);
  const Table notes = read("notes.csv");
  ASSERT_EQ(notes.csv.rows.size(), 3u);
  EXPECT_EQ(summary.notes, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(notes.at(i, "run_id"), std::to_string(m_run1));
    EXPECT_EQ(notes.at(i, "participant"), m_participants[1].code);
    const std::string utc = notes.at(i, "created_utc");  // ISO 8601 UTC
    EXPECT_TRUE(utc.size() >= 20 && utc[10] == 'T' && utc.back() == 'Z') << utc;
  }
  EXPECT_EQ(notes.at(0, "note"), "paused: no EMG for 0.12 s");
  EXPECT_EQ(notes.at(0, "step"), "1200");
  EXPECT_EQ(notes.at(1, "note"), "resumed");
  EXPECT_EQ(notes.at(1, "step"), "1200");
  EXPECT_EQ(notes.at(2, "note"), "participant, \"tired\"");
  EXPECT_EQ(notes.at(2, "step"), "");  // no step: a missing value
}

TEST_F(StudyExportTest, EveryRunIncludesTheOneOutsideAnyStudy) {
  const ExportSummary summary = exportStudy(*m_db, 0, out(), false);
  EXPECT_EQ(summary.runs, 10);
  EXPECT_EQ(summary.steps, 9000);
  const Table runs = read("runs.csv");
  const std::size_t r = runs.find("run_id", std::to_string(m_outside));
  EXPECT_EQ(runs.at(r, "study"), "");
  EXPECT_EQ(runs.at(r, "participant"), "");
  EXPECT_EQ(runs.at(r, "order_position"), "");
  EXPECT_EQ(runs.at(r, "parameters_version"), "");
  EXPECT_EQ(runs.at(r, "kind"), "simulated");
  EXPECT_EQ(read("summary.csv").csv.rows.size(), 3u);
}

TEST_F(StudyExportTest, SummaryHoldsTheHandComputedMeasures) {
  exportStudy(*m_db, 0, out(), false);
  const Table s = read("summary.csv");
  const std::size_t r0 = s.find("run_id", std::to_string(m_run0));
  EXPECT_EQ(number(s.at(r0, "mae_last5000_rad")), 0.5);
  EXPECT_EQ(s.at(r0, "mae_tail_steps"), "5000");
  EXPECT_EQ(number(s.at(r0, "mae_first1000_rad")), 1.0);
  EXPECT_EQ(number(s.at(r0, "emg_error")), 0.25);
  EXPECT_EQ(s.at(r0, "feedback_count"), "3");
  EXPECT_EQ(s.at(r0, "presses_reward"), "2");
  EXPECT_EQ(s.at(r0, "presses_punish"), "1");
  EXPECT_EQ(s.at(r0, "presses_refused"), "3");
  EXPECT_EQ(s.at(r0, "convergence_step"), "");  // never settles: -1 is a missing value
  EXPECT_EQ(s.at(r0, "steps"), "6000");
}

TEST_F(StudyExportTest, SummaryUsesEachRunsOwnParameters) {
  exportStudy(*m_db, 0, out(), false);
  const Table s = read("summary.csv");
  // version 2's tail of 1000 steps holds only the 0.125 part
  const std::size_t r1 = s.find("run_id", std::to_string(m_run1));
  EXPECT_EQ(number(s.at(r1, "mae_last5000_rad")), 0.125);
  EXPECT_EQ(s.at(r1, "mae_tail_steps"), "1000");
  EXPECT_EQ(number(s.at(r1, "mae_first1000_rad")), (500 * 0.375 + 500 * 0.125) / 1000);
  EXPECT_EQ(s.at(r1, "feedback_count"), "0");
}

TEST_F(StudyExportTest, AShortRunAveragesWhatItHasAndReportsItsConvergence) {
  exportStudy(*m_db, 0, out(), false);
  const Table s = read("summary.csv");
  const std::size_t r = s.find("run_id", std::to_string(m_outside));
  const double expected = (200 * 0.5 + 800 * 0.0625) / 1000;
  EXPECT_EQ(number(s.at(r, "mae_last5000_rad")), expected);
  EXPECT_EQ(s.at(r, "mae_tail_steps"), "1000");
  EXPECT_EQ(number(s.at(r, "mae_first1000_rad")), expected);
  EXPECT_EQ(s.at(r, "convergence_step"), "931");
  EXPECT_EQ(s.at(r, "participant"), "");
}

TEST_F(StudyExportTest, StepsAndPressesCarryTheirRunAndValues) {
  exportStudy(*m_db, m_study, out(), false);
  const Table steps = read("steps.csv");
  // run 0 comes first (lowest id), in step order
  EXPECT_EQ(steps.at(1001, "run_id"), std::to_string(m_run0));
  EXPECT_EQ(steps.at(1001, "participant"), m_participants[0].code);
  EXPECT_EQ(steps.at(1001, "step"), "1001");
  EXPECT_EQ(number(steps.at(1001, "error_rad")), -0.75);
  EXPECT_EQ(steps.at(20, "press_count"), "1");
  const Table presses = read("presses.csv");
  EXPECT_EQ(presses.at(2, "value"), "-0.5");
  EXPECT_EQ(presses.at(2, "applied_step"), "30");
  EXPECT_EQ(presses.at(2, "simulated"), "1");
  EXPECT_EQ(presses.at(0, "simulated"), "0");
  EXPECT_EQ(number(presses.at(0, "press_time_s")), 0.29);
  const Table emg = read("emg.csv");
  EXPECT_EQ(emg.at(0, "ch0"), "-128");
  EXPECT_EQ(emg.at(0, "ch1"), "127");
  EXPECT_EQ(emg.at(2, "ch7"), "-2");
}

TEST_F(StudyExportTest, ParticipantsAndParametersReadBackExactly) {
  exportStudy(*m_db, m_study, out(), false);
  const Table p = read("participants.csv");
  EXPECT_EQ(p.at(0, "participant"), m_participants[0].code);
  EXPECT_EQ(p.at(0, "comments"), kComments);  // comma, quotes, line break and UTF-8 intact
  EXPECT_EQ(p.at(1, "comments"), "");
  const auto& orders =
      conditionOrders()[static_cast<std::size_t>(m_participants[2].conditionOrder)];
  EXPECT_EQ(p.at(2, "condition_order"),
            std::string(orders[0]) + ", " + orders[1] + ", " + orders[2]);
  EXPECT_EQ(p.at(2, "enrol_index"), "2");
  const Table v = read("study_parameters.csv");
  EXPECT_EQ(v.at(1, "version"), "2");
  EXPECT_EQ(Parameters::fromJson(parseJson(v.at(1, "parameters"))).maeTailSteps, 1000);
  EXPECT_EQ(read("studies.csv").at(0, "parameters_version"), "2");
}

TEST_F(StudyExportTest, LinesEndWithLineFeedsOnly) {
  exportStudy(*m_db, 0, out(), false);
  for (const auto& [file, header] : documentedHeaders()) {
    const std::string text = readTextFile(out() / file);
    EXPECT_EQ(text.find('\r'), std::string::npos) << file;
    EXPECT_EQ(text.substr(0, text.find('\n')), joined(header)) << file;
  }
}

TEST_F(StudyExportTest, NoNameFromTheConsentStoreReachesTheExportOrTheDatabase) {
  const fs::path consentPath = m_dir / "consent.sqlite";
  {
    ConsentStore consent(consentPath.string());
    for (std::size_t i = 0; i < m_participants.size(); ++i) {
      ConsentRecord record;
      record.participantCode = m_participants[i].code;
      record.fullName = kNames[i];
      record.formVersion = "1.0";
      record.itemsAgreed = {"I agree."};
      record.experimenterConfirmed = true;
      consent.record(record);
    }
  }
  exportStudy(*m_db, 0, out(), false);
  std::vector<std::string> parts;
  for (const char* name : kNames) {
    const std::string full = name;
    parts.push_back(full);
    parts.push_back(full.substr(0, full.find(' ')));
    parts.push_back(full.substr(full.find(' ') + 1));
  }
  // the search finds a name where there is one
  const std::string consentBytes = bytesOf(consentPath);
  for (const std::string& part : parts)
    ASSERT_NE(consentBytes.find(part), std::string::npos) << part;

  std::vector<fs::path> files = {dbPath()};
  for (const auto& entry : fs::directory_iterator(out())) files.push_back(entry.path());
  EXPECT_EQ(files.size(), 1 + documentedHeaders().size());
  for (const fs::path& file : files) {
    const std::string bytes = bytesOf(file);
    ASSERT_FALSE(bytes.empty()) << file;
    for (const std::string& part : parts)
      EXPECT_EQ(bytes.find(part), std::string::npos) << part << " in " << file;
  }
}

TEST_F(StudyExportTest, RefusesAFolderThatIsNotEmptyWithoutForce) {
  fs::create_directories(out());
  writeTextFileAtomic(out() / "runs.csv", "old\n");
  EXPECT_THROW(exportStudy(*m_db, 0, out(), false), ExportError);
  EXPECT_EQ(readTextFile(out() / "runs.csv"), "old\n");  // untouched
  EXPECT_FALSE(fs::exists(out() / "steps.csv"));
}

TEST_F(StudyExportTest, WritesIntoAnEmptyExistingFolder) {
  fs::create_directories(out());
  EXPECT_NO_THROW(exportStudy(*m_db, 0, out(), false));
  EXPECT_TRUE(fs::exists(out() / "runs.csv"));
}

TEST_F(StudyExportTest, RefusesAPathThatIsAFile) {
  writeTextFileAtomic(out(), "a file\n");
  EXPECT_THROW(exportStudy(*m_db, 0, out(), true), ExportError);
}

TEST_F(StudyExportTest, ForceReplacesTheExportFilesAndKeepsOthers) {
  exportStudy(*m_db, 0, out(), false);
  writeTextFileAtomic(out() / "analysis.R", "keep me\n");
  ASSERT_TRUE(fs::exists(out() / "emg.csv"));
  // a second export of a database without EMG must not leave the first one's emg.csv behind
  build(m_dir / "second.sqlite", false);
  const ExportSummary summary = exportStudy(*m_db, m_study, out(), true);
  EXPECT_EQ(summary.emgSamples, 0);
  EXPECT_FALSE(fs::exists(out() / "emg.csv"));
  EXPECT_EQ(read("runs.csv").csv.rows.size(), 9u);  // the study's, not the first export's 10
  EXPECT_EQ(readTextFile(out() / "analysis.R"), "keep me\n");
  for (const auto& entry : fs::directory_iterator(out()))
    EXPECT_EQ(entry.path().extension(), entry.path().filename() == "analysis.R" ? ".R" : ".csv");
}

TEST_F(StudyExportTest, AnUnknownStudyFailsBeforeTheFolderIsMade) {
  EXPECT_THROW(exportStudy(*m_db, 999, out(), false), StoreError);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(StudyExportTest, ProgressRisesToOne) {
  std::vector<double> seen;
  exportStudy(*m_db, 0, out(), false, [&seen](double f) { seen.push_back(f); });
  ASSERT_GE(seen.size(), 11u);  // a start, one per run, an end
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

}  // namespace
}  // namespace acrl::store
