#include "core/store/database_writer.h"

#include <algorithm>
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
}

bool DatabaseWriter::finish(const std::string& status, const std::string& reason) {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_finalStatus = status;
    m_finalReason = reason;
    m_stopping = true;
  }
  m_wake.notify_all();
  if (m_thread.joinable()) m_thread.join();
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_finished;
}

WriterStatus DatabaseWriter::status() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_status;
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
  }
  try {
    db.append(m_runId, m_batch.records, m_batch.presses, m_emgBatch);
  } catch (const StoreError& e) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_status.lastError = e.what();
    return false;
  }
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_status.stepsCommitted += static_cast<std::int64_t>(m_batch.records.size());
  m_status.pressesCommitted += static_cast<std::int64_t>(m_batch.presses.size());
  m_status.emgCommitted += static_cast<std::int64_t>(m_emgBatch.size());
  m_status.lastError.clear();
  m_batch.records.clear();
  m_batch.presses.clear();
  m_emgBatch.clear();
  return true;
}

void DatabaseWriter::loop() {
  std::unique_ptr<StudyDatabase> db;
  try {
    db = std::make_unique<StudyDatabase>(m_path);
  } catch (const StoreError& e) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_status.lastError = e.what();
    return;
  }
  std::unique_lock<std::mutex> lock(m_mutex);
  while (true) {
    m_wake.wait_for(lock, m_interval, [this] { return m_stopping; });
    const bool stopping = m_stopping;
    lock.unlock();
    bool ok = flush(*db);
    if (stopping) {
      // one more try for a batch that failed, then end the run as asked
      if (!ok) ok = flush(*db);
      lock.lock();
      const std::string status = m_finalStatus, reason = m_finalReason;
      lock.unlock();
      if (ok && !status.empty()) {
        try {
          db->finishRun(m_runId, status, reason);
        } catch (const StoreError& e) {
          ok = false;
          const std::lock_guard<std::mutex> guard(m_mutex);
          m_status.lastError = e.what();
        }
      }
      const std::lock_guard<std::mutex> guard(m_mutex);
      m_finished = ok && !status.empty();
      return;
    }
    lock.lock();
  }
}

}  // namespace acrl::store
