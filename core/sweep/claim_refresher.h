#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "core/sweep/sweep_claim.h"

namespace acrl {

/// Keeps the claims a `sweep run` holds fresh (TaskClaim::refresh() every `every`, by default
/// kClaimRefresh) on a thread of its own, so that processes on other nodes see them as held,
/// however long a task runs, and take them over only kClaimLease after this process is gone.
class ClaimRefresher {
 public:
  explicit ClaimRefresher(std::chrono::milliseconds every = kClaimRefresh);
  ~ClaimRefresher();  ///< stops the thread
  ClaimRefresher(const ClaimRefresher&) = delete;
  ClaimRefresher& operator=(const ClaimRefresher&) = delete;

  /// `claim` is refreshed from now on, until release(); it must outlive that.
  void hold(const TaskClaim& claim);
  void release(const TaskClaim& claim);

 private:
  void loop();

  const std::chrono::milliseconds m_every;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::set<const TaskClaim*> m_held;
  bool m_stopping = false;
  std::thread m_thread;  ///< last: started once the members above exist
};

}  // namespace acrl
