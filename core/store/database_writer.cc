#include "core/store/database_writer.h"

#include <algorithm>
#include <filesystem>
#include <memory>

namespace acrl::store {

DatabaseWriter::DatabaseWriter(std::string path, std::int64_t runId, SessionLog& log,
                               std::chrono::milliseconds interval)
    : m_path(std::move(path)),
      m_runId(runId),
      m_log(log),
      m_reader(log.addReader()),
      m_interval(std::min(interval, std::chrono::milliseconds(1000))) {
  m_thread = std::thread([this] { loop(); });
}

DatabaseWriter::~DatabaseWriter() {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_stopping = true;
  }
  m_wake.notify_all();
  if (m_thread.joinable()) m_thread.join();
}

void DatabaseWriter::pushEmg(const std::vector<EmgRow>& samples) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_emgPending.insert(m_emgPending.end(), samples.begin(), samples.end());
  m_emgAll.insert(m_emgAll.end(), samples.begin(), samples.end());
}

void DatabaseWriter::pushNote(RunNote note) {
  if (note.createdUtc.empty()) note.createdUtc = utcNow();  // made now, written up to a tick later
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_notesPending.push_back(std::move(note));
}

bool DatabaseWriter::stopAndJoin(RunStatus status, const std::string& reason, bool discarding) {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (m_status.finished) return true;
    m_finalStatus = status;
    m_finalReason = reason;
    m_discarding = discarding;
    m_stopping = true;
  }
  m_wake.notify_all();
  // a writer that gave up on an earlier finish() runs once more, for this try
  if (!m_thread.joinable()) m_thread = std::thread([this] { loop(); });
  m_thread.join();
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_status.finished;
}

bool DatabaseWriter::finish(RunStatus status, const std::string& reason) {
  return stopAndJoin(status, reason, false);
}

bool DatabaseWriter::discard(RunStatus status, const std::string& reason) {
  return stopAndJoin(status, reason, true);
}

WriterStatus DatabaseWriter::status() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_status;
}

std::vector<EmgRow> DatabaseWriter::allEmg() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_emgAll;
}

bool DatabaseWriter::flush(StudyDatabase& db) {
  // take what arrived since the last tick; a batch that failed before is still held
  SessionBatch fresh = m_log.read(m_reader);
  m_batch.records.insert(m_batch.records.end(), fresh.records.begin(), fresh.records.end());
  m_batch.presses.insert(m_batch.presses.end(), fresh.presses.begin(), fresh.presses.end());
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_emgBatch.insert(m_emgBatch.end(), m_emgPending.begin(), m_emgPending.end());
    m_emgPending.clear();
    m_notesBatch.insert(m_notesBatch.end(), m_notesPending.begin(), m_notesPending.end());
    m_notesPending.clear();
  }
  try {
    db.append(m_runId, m_batch.records, m_batch.presses, m_emgBatch, m_notesBatch);
  } catch (const StoreError& e) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_status.lastError = e.what();
    m_status.stepsUnsaved = static_cast<std::int64_t>(m_batch.records.size());
    m_status.pressesUnsaved = static_cast<std::int64_t>(m_batch.presses.size());
    m_status.emgUnsaved = static_cast<std::int64_t>(m_emgBatch.size());
    m_status.notesUnsaved = static_cast<std::int64_t>(m_notesBatch.size());
    return false;
  }
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_status.stepsCommitted += static_cast<std::int64_t>(m_batch.records.size());
  m_status.pressesCommitted += static_cast<std::int64_t>(m_batch.presses.size());
  m_status.emgCommitted += static_cast<std::int64_t>(m_emgBatch.size());
  m_status.notesCommitted += static_cast<std::int64_t>(m_notesBatch.size());
  m_status.stepsUnsaved = m_status.pressesUnsaved = m_status.emgUnsaved = 0;
  m_status.notesUnsaved = 0;
  m_status.lastError.clear();
  m_batch.records.clear();
  m_batch.presses.clear();
  m_emgBatch.clear();
  m_notesBatch.clear();
  return true;
}

void DatabaseWriter::dropHeld() {
  m_log.read(m_reader);
  m_batch = {};
  m_emgBatch.clear();
  m_notesBatch.clear();
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_emgPending.clear();
  m_notesPending.clear();
  m_status.stepsUnsaved = m_status.pressesUnsaved = m_status.emgUnsaved = 0;
  m_status.notesUnsaved = 0;
}

bool DatabaseWriter::end(StudyDatabase* db, bool ok) {
  std::unique_lock<std::mutex> lock(m_mutex);
  const std::optional<RunStatus> status = m_finalStatus;
  const std::string reason = m_finalReason;
  lock.unlock();
  if (!ok || !db || !status) return false;
  try {
    db->finishRun(m_runId, *status, reason);
  } catch (const StoreError& e) {
    lock.lock();
    m_status.lastError = e.what();
    return false;
  }
  lock.lock();
  m_status.lastError.clear();
  m_status.finished = true;
  return true;
}

void DatabaseWriter::loop() {
  std::unique_ptr<StudyDatabase> db;
  // a database that cannot be opened now (locked, gone for a moment) is tried again each tick
  const auto connected = [this, &db] {
    if (db) return true;
    try {
      db = std::make_unique<StudyDatabase>(m_path);
      return true;
    } catch (const StoreError& e) {
      const std::lock_guard<std::mutex> lock(m_mutex);
      m_status.lastError = e.what();
      return false;
    }
  };
  std::unique_lock<std::mutex> lock(m_mutex);
  while (true) {
    m_wake.wait_for(lock, m_interval, [this] { return m_stopping; });
    const bool stopping = m_stopping, discarding = m_discarding;
    lock.unlock();
    if (discarding) {
      dropHeld();
      end(connected() ? db.get() : nullptr, true);
      return;
    }
    bool ok = connected() && flush(*db);
    if (stopping) {
      // one more try for a batch that failed, then end the run as asked
      if (!ok) ok = connected() && flush(*db);
      end(db.get(), ok);
      return;
    }
    lock.lock();
  }
}

std::int64_t saveRunCopy(const std::string& path, const RunCopy& run) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec))
    throw StoreError(path + " already exists; choose a new file");
  StudyDatabase db(path);
  RunInfo info = run.info;
  info.studyId = 0;  // neither the study nor the participant exists in the new file
  info.participantId = 0;
  info.orderPosition = -1;
  info.parametersVersion = 0;
  const std::int64_t id = db.createRun(info);
  if (!run.calibrationJson.empty()) db.addCalibration(id, run.calibrationJson);
  db.append(id, run.steps, run.presses, run.emg, run.notes);
  db.finishRun(id, run.status, run.statusReason);
  return id;
}

}  // namespace acrl::store
