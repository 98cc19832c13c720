#include "core/session/session_log.h"

#include <stdexcept>

namespace acrl {

SessionLog::SessionLog(std::int64_t steps) {
  m_records.reserve(static_cast<std::size_t>(steps));
  // presses are rarer than steps: the paper's sim(C+F) gives about one per ten steps
  m_presses.reserve(static_cast<std::size_t>(steps / 4 + 64));
}

void SessionLog::append(const StepRecord& record, const std::vector<PressEvent>& presses) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_records.push_back(record);
  m_presses.insert(m_presses.end(), presses.begin(), presses.end());
}

int SessionLog::addReader() {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_cursors.push_back({});
  return static_cast<int>(m_cursors.size()) - 1;
}

SessionBatch SessionLog::read(int reader) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (reader < 0 || reader >= static_cast<int>(m_cursors.size()))
    throw std::out_of_range("SessionLog::read: unknown reader");
  Cursor& at = m_cursors[static_cast<std::size_t>(reader)];
  SessionBatch batch;
  batch.records.assign(m_records.begin() + static_cast<std::ptrdiff_t>(at.record), m_records.end());
  batch.presses.assign(m_presses.begin() + static_cast<std::ptrdiff_t>(at.press), m_presses.end());
  at.record = m_records.size();
  at.press = m_presses.size();
  return batch;
}

SessionBatch SessionLog::all() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return SessionBatch{m_records, m_presses};
}

std::int64_t SessionLog::size() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return static_cast<std::int64_t>(m_records.size());
}

}  // namespace acrl
