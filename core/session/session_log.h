#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/session/press_queue.h"
#include "core/study/step_record.h"

namespace acrl {

/// What a reader has not seen yet: the records and presses since its last read.
struct SessionBatch {
  std::vector<StepRecord> records;
  std::vector<PressEvent> presses;
};

/// The append-only log of one session, written by the runner and read by any number of
/// readers (the GUI's plots, the database writer), each at its own pace through its own cursor.
/// No reader can miss or see twice a record: a read returns exactly what was appended since
/// that reader's previous read.
///
/// Thread contract: append() from the runner thread; addReader()/read() from any thread. One
/// mutex guards everything; append() holds it for one copy into preallocated storage.
class SessionLog {
 public:
  /// Storage for `steps` records is reserved up front, so that append() never allocates.
  explicit SessionLog(std::int64_t steps);

  void append(const StepRecord& record, const std::vector<PressEvent>& presses);

  /// A new reader that starts at the beginning of the log.
  int addReader();
  /// Everything appended since `reader`'s last read.
  SessionBatch read(int reader);

  /// Everything appended so far, whatever the readers have read.
  SessionBatch all() const;

  std::int64_t size() const;

 private:
  struct Cursor {
    std::size_t record = 0, press = 0;
  };
  mutable std::mutex m_mutex;
  std::vector<StepRecord> m_records;  // guarded by m_mutex
  std::vector<PressEvent> m_presses;  // guarded by m_mutex
  std::vector<Cursor> m_cursors;      // guarded by m_mutex
};

}  // namespace acrl
