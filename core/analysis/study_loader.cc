#include "core/analysis/study_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>

#include "core/batch/batch_summary.h"
#include "core/io/csv.h"
#include "core/io/json.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "core/study/conditions.h"

namespace acrl::analysis {
namespace {

bool isSimulatedCondition(const std::string& code) { return code == "simC" || code == "simCF"; }

// Why a stored run is left out, or empty when it is analysed (steps and window aside).
std::string exclusionReason(const store::RunRow& run) {
  using store::RunKind;
  using store::RunStatus;
  switch (run.status) {
    case RunStatus::kPlanned:
      return "planned, not run";
    case RunStatus::kRunning:
      return "still running (or the application stopped during it)";
    case RunStatus::kInterrupted:
      return "interrupted: the application stopped during the run";
    case RunStatus::kDiverged:
      return run.statusReason.empty() ? "diverged: the agent produced a non-finite value"
                                      : "diverged: " + run.statusReason;
    case RunStatus::kAborted:
      return run.statusReason.empty() ? "aborted" : "aborted: " + run.statusReason;
    case RunStatus::kComplete:
      break;
  }
  if (run.info.kind == RunKind::kPractice) return "practice run";
  const std::string& code = run.info.condition;
  if (run.info.kind == RunKind::kSession && isHumanCondition(code)) return {};
  if (run.info.kind == RunKind::kSimulated && isSimulatedCondition(code)) return {};
  return std::string("a ") + store::runKindName(run.info.kind) + " run of condition " + code +
         " is not part of the analyses";
}

// Excludes runs whose window length differs from the first analysed run's: figures 1-3 share
// one window axis.
void dropOtherWindows(StudyData& data,
                      const std::vector<std::pair<AnalysedRun, std::string>>& loaded) {
  for (const auto& [run, status] : loaded) {
    if (run.windowSteps == data.params.task.trajectory.windowSteps) {
      data.runs.push_back(run);
      continue;
    }
    data.excluded.push_back({run.runId, run.condition, run.participant, status,
                             "window of " + std::to_string(run.windowSteps) + " steps, not " +
                                 std::to_string(data.params.task.trajectory.windowSteps)});
  }
}

void keepParticipantsWithRuns(StudyData& data, const std::vector<std::string>& enrolled) {
  for (const std::string& code : enrolled) {
    const bool has = std::any_of(data.runs.begin(), data.runs.end(),
                                 [&](const AnalysedRun& r) { return r.participant == code; });
    if (has) data.participants.push_back(code);
  }
}

// Per-step CSV of a batch run: every column of stepRecordColumns(), as StepRecords. A file
// written before the presses were counted apart (no reward_count, punish_count, refused_count)
// gets them from its summed press values and the run's button values.
std::vector<StepRecord> readStepCsv(const std::filesystem::path& file,
                                    const FeedbackConfig& buttons) {
  const std::string name = file.string();
  const CsvTable table = readCsvFile(name);
  constexpr std::size_t kFirstCount = 17;  // reward_count: the columns from here on are newer
  const auto has = [&table](const std::string& column) {
    return std::find(table.header.begin(), table.header.end(), column) != table.header.end();
  };
  const bool countsApart = has(stepRecordColumns()[kFirstCount]);
  const std::size_t columns = countsApart ? kStepRecordFields : kFirstCount;
  std::array<std::size_t, kStepRecordFields> col{};
  for (std::size_t i = 0; i < columns; ++i) col[i] = table.column(stepRecordColumns()[i], name);
  std::vector<StepRecord> records;
  records.reserve(table.rows.size());
  std::array<double, kStepRecordFields> values{};
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    for (std::size_t i = 0; i < columns; ++i) {
      const auto v = parseDouble(table.rows[row][col[i]]);
      if (!v || !std::isfinite(*v))
        throw AnalysisError(name + " line " + std::to_string(table.lines[row]) + ": bad " +
                            stepRecordColumns()[i]);
      values[i] = *v;
    }
    records.push_back(stepRecordFromValues(values));
    StepRecord& r = records.back();
    if (!countsApart) {
      r.rewardCount =
          rewardsFromPressSum(r.presses, r.pressCount, buttons.rewardValue, buttons.punishValue);
      r.punishCount = r.pressCount - r.rewardCount;
    }
    if (r.step < 0)
      throw AnalysisError(name + " line " + std::to_string(table.lines[row]) + ": negative step");
  }
  return records;
}

}  // namespace

StudyData loadStudy(const store::StudyDatabase& db, std::int64_t studyId,
                    const LoadProgress& progress) {
  try {
    const store::StudyRow study = db.study(studyId);
    StudyData data;
    data.name = study.name;
    data.source = db.path();
    const std::vector<store::RunRow> runs = db.runs(studyId);
    std::vector<std::pair<AnalysedRun, std::string>> loaded;
    std::set<std::pair<std::string, std::string>> seen;  // (participant, condition) analysed
    int done = 0;
    for (const store::RunRow& row : runs) {
      if (progress) progress(done++, static_cast<int>(runs.size()));
      const auto exclude = [&](const std::string& why) {
        data.excluded.push_back({row.id, row.info.condition, row.participantCode,
                                 store::runStatusName(row.status), why});
      };
      if (const std::string why = exclusionReason(row); !why.empty()) {
        exclude(why);
        continue;
      }
      if (row.stepsLogged == 0) {
        exclude("no steps logged");
        continue;
      }
      const bool human = isHumanCondition(row.info.condition);
      if (human && !seen.insert({row.participantCode, row.info.condition}).second) {
        exclude("a second complete run of this participant and condition; the first is analysed");
        continue;
      }
      Parameters params;
      try {
        params = Parameters::fromJson(parseJson(row.info.parametersJson));
      } catch (const std::exception& e) {
        exclude(std::string("unreadable parameters: ") + e.what());
        continue;
      }
      AnalysedRun run;
      run.runId = row.id;
      run.condition = row.info.condition;
      run.participant = human ? row.participantCode : std::string();
      run.seed = row.info.seed;
      run.arm = row.info.arm;
      run.source = "run " + std::to_string(row.id);
      analyseSteps(db.steps(row.id), params, run);
      if (loaded.empty()) data.params = params;
      loaded.emplace_back(std::move(run), store::runStatusName(row.status));
    }
    if (progress) progress(done, static_cast<int>(runs.size()));
    dropOtherWindows(data, loaded);
    std::vector<std::string> enrolled;
    for (const store::ParticipantRow& p : db.participants(studyId)) enrolled.push_back(p.code);
    keepParticipantsWithRuns(data, enrolled);
    return data;
  } catch (const store::StoreError& e) {
    throw AnalysisError(e.what());
  }
}

StudyData loadBatchFolder(const std::filesystem::path& dir, const LoadProgress& progress) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw AnalysisError(dir.string() + ": no such batch folder");
  try {
    StudyData data;
    data.name =
        dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
    data.source = dir.string();
    const Parameters params = readParametersFile((dir / "parameters.txt").string());
    data.params = params;
    const std::filesystem::path runsFile = dir / "runs.csv";
    const std::vector<RunRow> rows = parseRunsCsv(readTextFile(runsFile), runsFile.string());
    std::vector<std::pair<AnalysedRun, std::string>> loaded;
    int done = 0;
    for (const RunRow& row : rows) {
      if (progress) progress(done++, static_cast<int>(rows.size()));
      const auto exclude = [&](const std::string& why) {
        data.excluded.push_back({0, row.condition, {}, row.status, why});
      };
      if (row.diverged()) {
        exclude("diverged at step " + std::to_string(row.divergedStep) + " (" + row.divergedValue +
                " is not finite); seed " + std::to_string(row.seed));
        continue;
      }
      if (!isSimulatedCondition(row.condition)) {
        exclude("a participant condition run from scripted inputs, not a participant");
        continue;
      }
      if (row.file.empty()) {
        exclude("no per-step CSV (the batch ran with --no-steps)");
        continue;
      }
      AnalysedRun run;
      run.condition = row.condition;
      run.seed = row.seed;
      run.arm = params.arm;
      run.source = row.file;
      const std::vector<StepRecord> records = readStepCsv(dir / row.file, params.feedback);
      if (records.empty()) {
        exclude("no steps in " + row.file);
        continue;
      }
      analyseSteps(records, params, run);
      loaded.emplace_back(std::move(run), store::runStatusName(store::RunStatus::kComplete));
    }
    if (progress) progress(done, static_cast<int>(rows.size()));
    dropOtherWindows(data, loaded);
    return data;
  } catch (const AnalysisError&) {
    throw;
  } catch (const std::exception& e) {  // FileError, CsvError, BatchError, ParameterError
    throw AnalysisError(e.what());
  }
}

}  // namespace acrl::analysis
