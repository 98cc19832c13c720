#include "core/sweep/claim_refresher.h"

namespace acrl {

ClaimRefresher::ClaimRefresher(std::chrono::milliseconds every)
    : m_every(every), m_thread([this] { loop(); }) {}

ClaimRefresher::~ClaimRefresher() {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_stopping = true;
  }
  m_wake.notify_all();
  m_thread.join();
}

void ClaimRefresher::hold(const TaskClaim& claim) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_held.insert(&claim);
}

void ClaimRefresher::release(const TaskClaim& claim) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_held.erase(&claim);
}

void ClaimRefresher::loop() {
  std::unique_lock<std::mutex> lock(m_mutex);
  while (!m_wake.wait_for(lock, m_every, [this] { return m_stopping; }))
    for (const TaskClaim* claim : m_held) claim->refresh();  // a failure: the lease decides
}

}  // namespace acrl
