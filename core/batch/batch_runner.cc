#include "core/batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/io/number_format.h"
#include "core/io/output_folder.h"
#include "core/io/text_file.h"

namespace acrl {
namespace fs = std::filesystem;

namespace {

std::string runFileName(const BatchTask& task) {
  return "runs/" + std::string(task.condition->code) + "-seed" + std::to_string(task.seed) + ".csv";
}

void sortRows(std::vector<RunRow>& rows, const std::vector<const Condition*>& order) {
  const auto rank = [&order](const std::string& code) {
    for (std::size_t i = 0; i < order.size(); ++i)
      if (order[i]->code == code) return static_cast<int>(i);
    return static_cast<int>(order.size());
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const RunRow& a, const RunRow& b) {
    const int ra = rank(a.condition), rb = rank(b.condition);
    return ra != rb ? ra < rb : a.run < b.run;
  });
}

// The output folder, refused as a BatchError (a usage error) when it may not be written.
std::unique_ptr<OutputFolder> openOutput(const fs::path& outDir, bool force, const char* program) {
  if (outDir.empty()) throw BatchError("no output folder given");
  try {
    auto out = std::make_unique<OutputFolder>(outDir, force, program);
    std::error_code ec;
    fs::create_directory(out->dir() / "runs", ec);
    if (ec)
      throw FileError("cannot create " + (out->dir() / "runs").string() + ": " + ec.message());
    return out;
  } catch (const OutputFolderError& e) {
    throw BatchError(e.what());
  }
}

// Swaps the finished folder in; what the user should hear of it goes into `notes`.
void commitOutput(OutputFolder& out, std::vector<std::string>& notes) {
  try {
    out.commit();
  } catch (const OutputFolderError& e) {
    throw BatchError(e.what());
  }
  notes = out.leftovers();
  if (!out.keptFiles().empty())
    notes.push_back("kept " + std::to_string(out.keptFiles().size()) + " file(s) of " +
                    out.target().string() + " that acrl-cli did not write there");
}

// The per-step CSVs, formatted and written by a thread of their own beside the runs, so that
// a run's simulation does not wait for its text or the disk (README "Benchmarks"). At most
// `maxWaiting` runs' records wait for it: when it is that far behind (more workers than it can
// keep up with), the worker that finished a run formats and writes its file itself, so that no
// one waits and every core stays busy; with `maxWaiting` 0 there is no writer thread and every
// worker writes its own. Once a file is written its records' memory goes back to the workers
// for their next runs (takeRecords()), so that the batch's memory stays the same few buffers
// rather than new pages for every run. The first error stops it; add() then refuses more and
// finish() throws it.
class StepFileWriter {
 public:
  StepFileWriter(const OutputFolder& out, std::size_t maxWaiting)
      : m_out(out), m_maxWaiting(maxWaiting) {
    if (m_maxWaiting > 0) m_thread = std::thread([this] { work(); });
  }
  ~StepFileWriter() {
    stop();
    if (m_thread.joinable()) m_thread.join();
  }
  StepFileWriter(const StepFileWriter&) = delete;
  StepFileWriter& operator=(const StepFileWriter&) = delete;

  // The run's file, handed to the writer thread or, when it is behind, written here with the
  // worker's own `buffer`; false once writing has failed (the batch stops).
  bool add(std::string file, std::vector<StepRecord> records, TextBuffer& buffer) {
    {
      const std::lock_guard<std::mutex> lock(m_mutex);
      if (m_failure) return false;
      if (m_waiting.size() < m_maxWaiting) {
        m_waiting.push_back({std::move(file), std::move(records)});
        m_changed.notify_all();
        return true;
      }
    }
    return write(buffer, file, records);
  }

  // the memory of records already written, for a worker's next run (empty if none is free)
  std::vector<StepRecord> takeRecords() {
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (m_free.empty()) return {};
    std::vector<StepRecord> records = std::move(m_free.back());
    m_free.pop_back();
    return records;
  }

  // Writes files still waiting, with the worker's own `buffer`, until none is left: a worker
  // with no run left to do helps, so that the batch does not end with the writer thread
  // alone on one core. A failure stops it; finish() says why.
  void drain(TextBuffer& buffer) {
    Item item;
    while (nextWaiting(item, false))
      if (!write(buffer, item.file, item.records)) return;
  }

  // waits until every file added is written; rethrows the first error
  void finish() {
    stop();
    if (m_thread.joinable()) m_thread.join();
    if (m_failure) std::rethrow_exception(m_failure);
  }

 private:
  struct Item {
    std::string file;
    std::vector<StepRecord> records;
  };

  void stop() {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_stopping = true;
    m_changed.notify_all();
  }

  // formats the records into `text` (a buffer kept for many files: its pages are touched
  // once) and writes them; false, with the error kept, if that fails
  bool write(TextBuffer& text, const std::string& file, std::vector<StepRecord>& records) {
    try {
      text.clear();
      appendStepRecordsCsv(text, records);
      records.clear();
      {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_free.push_back(std::move(records));
      }
      m_out.writeFile(file, text.view());
      return true;
    } catch (...) {
      const std::lock_guard<std::mutex> lock(m_mutex);
      if (!m_failure) m_failure = std::current_exception();
      m_waiting.clear();
      m_changed.notify_all();
      return false;
    }
  }

  // The next file waiting, moved into `item`; with `wait`, until there is one or the writer
  // stops. False when there is none to write, or writing has failed.
  bool nextWaiting(Item& item, bool wait) {
    std::unique_lock<std::mutex> lock(m_mutex);
    if (wait)
      m_changed.wait(lock, [this] { return m_stopping || m_failure || !m_waiting.empty(); });
    if (m_failure || m_waiting.empty()) return false;
    item = std::move(m_waiting.front());
    m_waiting.pop_front();
    return true;
  }

  void work() {
    TextBuffer text;
    Item item;
    while (nextWaiting(item, true))
      if (!write(text, item.file, item.records)) return;
  }

  const OutputFolder& m_out;
  const std::size_t m_maxWaiting;
  std::mutex m_mutex;
  std::condition_variable m_changed;
  std::deque<Item> m_waiting;
  std::vector<std::vector<StepRecord>> m_free;  // written records' memory, for the next runs
  bool m_stopping = false;
  std::exception_ptr m_failure;
  std::thread m_thread;  // started once the members it uses are made
};

// How many runs' records may wait for the writer thread. While a core is left over for it
// (fewer workers than cores) it formats and writes beside the runs. With a worker on every core
// it could only take turns with them, so each worker writes its own run's file at once, while
// the records are still in its core's cache: none wait.
std::size_t stepFilesWaiting(int jobs) {
  const unsigned cores = std::thread::hardware_concurrency();  // 0: not known
  if (cores != 0 && static_cast<unsigned>(jobs) >= cores) return 0;
  return static_cast<std::size_t>(jobs) + 1;
}

}  // namespace

BatchResult runBatch(const BatchOptions& options, const BatchProgress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (options.conditions.empty()) throw BatchError("no conditions to run");
  if (options.runs < 1) throw BatchError("runs must be at least 1");

  // fail on bad parameters or missing inputs before touching the disk
  const std::vector<BatchTask> tasks =
      planBatch(options.conditions, options.runs, options.seed, options.shard);
  for (const Condition* c : options.conditions) checkRunInputs(options.params, *c, options.inputs);
  const std::unique_ptr<OutputFolder> out =
      openOutput(options.outDir, options.force, "acrl-cli batch");

  const int jobs = std::clamp(options.jobs, 1, std::max(1, static_cast<int>(tasks.size())));
  std::optional<StepFileWriter> stepFiles;
  if (options.writeSteps) stepFiles.emplace(*out, stepFilesWaiting(jobs));
  std::vector<RunRow> rows(tasks.size());
  std::atomic<std::size_t> next{0};
  std::mutex progressMutex;
  int done = 0;
  std::exception_ptr failure;
  std::mutex failureMutex;

  const auto worker = [&]() {
    TextBuffer stepText;              // this worker's buffer, when it writes a run's file itself
    std::vector<StepRecord> records;  // the memory of this worker's last run's records
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size()) {
        if (stepFiles) stepFiles->drain(stepText);
        return;
      }
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (failure) return;
      }
      try {
        const BatchTask& task = tasks[i];
        const auto runStart = Clock::now();
        if (stepFiles) records = stepFiles->takeRecords();
        RunResult result = simulateRun(options.params, *task.condition, task.seed, options.inputs,
                                       std::move(records));
        RunRow& row = rows[i];
        row.condition = std::string(task.condition->code);
        row.run = task.run;
        row.seed = task.seed;
        row.mae = result.metrics.mae;
        row.maeFirst1000 = result.metrics.maeFirst1000;
        row.emgError = result.metrics.emgError;
        row.feedbackCount = result.metrics.feedbackCount;
        row.rewardCount = result.metrics.rewardCount;
        row.punishCount = result.metrics.punishCount;
        row.refusedCount = result.metrics.refusedCount;
        row.convergenceStep = result.metrics.convergenceStep;
        row.seconds = std::chrono::duration<double>(Clock::now() - runStart).count();
        if (result.divergence.happened()) {
          row.status = "diverged";
          row.divergedStep = result.divergence.step;
          row.divergedValue = result.divergence.value;
        }
        if (stepFiles) {
          row.file = runFileName(task);
          if (!stepFiles->add(row.file, std::move(result.records), stepText))
            return;  // finish() says why
        } else {
          records = std::move(result.records);
        }
        std::lock_guard<std::mutex> lock(progressMutex);
        ++done;
        if (progress) progress(done, static_cast<int>(tasks.size()));
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };

  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stepFiles) stepFiles->finish();

  BatchResult result;
  result.rows = std::move(rows);  // in plan order: condition, then run
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();

  JsonValue extra = JsonValue::object();
  extra["seed"] = static_cast<double>(options.seed);
  extra["runs_per_condition"] = options.runs;
  extra["shard"] = options.shard.toString();
  extra["jobs"] = jobs;
  JsonValue codes = JsonValue::array();
  for (const Condition* c : options.conditions) codes.push(std::string(c->code));
  extra["conditions_run"] = codes;
  for (const Condition* c : options.conditions)
    if (c->control == ControlKind::kHuman)
      extra["control_source"] =
          options.inputs.controlName.empty() ? "scripted" : options.inputs.controlName;
  if (options.summaryExtra.isObject())
    for (const auto& [key, value] : options.summaryExtra.asObject()) extra[key] = value;
  writeBatchFiles(*out, result.rows, options.params, result.seconds, extra);
  commitOutput(*out, result.notes);
  return result;
}

BatchResult mergeBatches(const std::vector<fs::path>& shardDirs, const fs::path& outDir,
                         bool force) {
  if (shardDirs.empty()) throw BatchError("no shard folders to merge");
  std::optional<Parameters> params;
  BatchResult merged;
  std::set<std::pair<std::string, std::uint64_t>> seen;
  std::vector<std::pair<fs::path, RunRow>> sources;
  JsonValue extra = JsonValue::object();
  std::string sweepKey, conditionsKey;
  std::optional<int> shardCount;
  std::set<int> shardsSeen;
  std::set<std::pair<std::string, std::uint64_t>> planned;  // the runs the shards should hold
  std::error_code ec;
  for (const fs::path& dir : shardDirs) {
    const fs::path out = fs::weakly_canonical(outDir, ec), shard = fs::weakly_canonical(dir, ec);
    const auto mismatch = std::mismatch(shard.begin(), shard.end(), out.begin(), out.end());
    if (mismatch.first == shard.end())
      throw BatchError("the output folder " + outDir.string() + " is (inside) the shard " +
                       dir.string() + "; merge into a new folder");
  }

  for (const fs::path& dir : shardDirs) {
    Parameters p;
    try {
      p = readParametersFile((dir / "parameters.txt").string());
    } catch (const FileError& e) {
      throw BatchError(std::string(e.what()) + " (is " + dir.string() + " a batch folder?)");
    } catch (const ParameterError& e) {
      throw BatchError(e.what());
    }
    if (params && *params != p)
      throw BatchError(dir.string() + " was run with other parameters than " +
                       shardDirs.front().string() + "; shards of one sweep must match");
    params = p;
    try {
      const JsonValue summary = parseJson(readTextFile(dir / "summary.json"));
      merged.seconds += summary.at("seconds").asNumber();
      const std::string sweep = formatDouble(summary.at("seed").asNumber()) + " x " +
                                formatDouble(summary.at("runs_per_condition").asNumber());
      if (sweepKey.empty()) {
        sweepKey = sweep;
        extra["seed"] = summary.at("seed");
        extra["runs_per_condition"] = summary.at("runs_per_condition");
      } else if (sweep != sweepKey) {
        throw BatchError(dir.string() + " belongs to another sweep (seed x runs " + sweep +
                         ", not " + sweepKey + ")");
      }
      const auto shard = Shard::parse(summary.at("shard").asString());
      if (!shard) throw BatchError("\"shard\" is not I/N");
      std::vector<const Condition*> conditions;
      for (const JsonValue& code : summary.at("conditions_run").asArray()) {
        const Condition* c = findCondition(code.asString());
        if (!c) throw BatchError("unknown condition \"" + code.asString() + "\"");
        conditions.push_back(c);
      }
      // a recorded control signal's source and calibration hold for the whole sweep
      for (const char* key : {"control_source", "emg"})
        if (summary.contains(key)) extra[key] = summary.at(key);
      const std::string conditionList = summary.at("conditions_run").dump(0);
      if (conditionsKey.empty()) conditionsKey = conditionList;
      if (conditionList != conditionsKey)
        throw BatchError(dir.string() + " ran conditions " + conditionList + ", the others " +
                         conditionsKey);
      for (const BatchTask& t :
           planBatch(conditions, static_cast<int>(summary.at("runs_per_condition").asNumber()),
                     static_cast<std::uint64_t>(summary.at("seed").asNumber()), *shard))
        planned.insert({std::string(t.condition->code), t.seed});
      if (shardCount && *shardCount != shard->count)
        throw BatchError(dir.string() + " is a shard of " + std::to_string(shard->count) +
                         ", the others of " + std::to_string(*shardCount));
      shardCount = shard->count;
      if (!shardsSeen.insert(shard->index).second)
        throw BatchError(dir.string() + " repeats shard " + shard->toString());
    } catch (const BatchError&) {
      throw;
    } catch (const std::exception& e) {
      throw BatchError((dir / "summary.json").string() + ": " + e.what());
    }
    const fs::path runsFile = dir / "runs.csv";
    std::vector<RunRow> rows;
    try {
      rows = parseRunsCsv(readTextFile(runsFile), runsFile.string());
    } catch (const FileError& e) {
      throw BatchError(e.what());
    }
    for (const RunRow& r : rows) {
      if (!seen.insert({r.condition, r.seed}).second)
        throw BatchError(runsFile.string() + ": run " + r.condition + " seed " +
                         std::to_string(r.seed) + " appears in more than one shard");
      if (!r.file.empty() && !fs::is_regular_file(dir / r.file, ec))
        throw BatchError((dir / r.file).string() + " is missing");
      sources.emplace_back(dir, r);
    }
  }
  std::set<std::pair<std::string, std::uint64_t>> held(seen.begin(), seen.end());
  if (held != planned && shardsSeen.size() == static_cast<std::size_t>(shardCount.value_or(0)))
    throw BatchError("the shards' runs.csv files do not hold exactly the sweep's runs (" +
                     std::to_string(held.size()) + " held, " + std::to_string(planned.size()) +
                     " planned)");

  if (static_cast<int>(shardsSeen.size()) != *shardCount) {
    std::string missing;
    for (int i = 1; i <= *shardCount; ++i)
      if (!shardsSeen.count(i))
        missing += (missing.empty() ? "" : ", ") + Shard{i, *shardCount}.toString();
    throw BatchError("shards missing from the sweep: " + missing);
  }

  const std::unique_ptr<OutputFolder> out = openOutput(outDir, force, "acrl-cli merge");
  for (auto& [dir, row] : sources) {
    if (!row.file.empty()) {
      const fs::path from = dir / row.file;
      const fs::path to = out->dir() / row.file;
      fs::create_directories(to.parent_path(), ec);
      fs::create_hard_link(from, to, ec);
      if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
      if (ec)
        throw FileError("cannot copy " + from.string() + " to " + to.string() + ": " +
                        ec.message());
    }
    merged.rows.push_back(row);
  }
  std::vector<const Condition*> order;  // as the shards list them
  for (const RunRow& r : merged.rows) {
    const Condition* c = findCondition(r.condition);
    if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
  }
  sortRows(merged.rows, order);
  extra["shards"] = static_cast<int>(shardDirs.size());
  extra["shard"] = std::string("1/1");  // the merged folder is the whole sweep
  writeBatchFiles(*out, merged.rows, *params, merged.seconds, extra);
  commitOutput(*out, merged.notes);
  return merged;
}

}  // namespace acrl
