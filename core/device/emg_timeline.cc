#include "core/device/emg_timeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl::myo {
namespace {

constexpr int kRotation = static_cast<int>(kEmgCharacteristics.size());              // EmgData0..3
constexpr double kNotificationPeriodS = kSamplesPerNotification / kEmgSampleRateHz;  // 10 ms
// Bluetooth batches notifications into connection events, and a busy host (BlueZ, D-Bus, the
// GUI) can hold a backlog back for a few hundred ms and then deliver it at once: a silence
// alone does not mean loss. Below this silence the rotation alone says what was lost; above it
// (the watchdog's stale-link time: the link was as good as gone) the clock also counts whole
// rotations.
constexpr double kLongSilenceS = 1.0;

}  // namespace

void EmgTimeline::add(int characteristic, const EmgPacket& packet, double arrivalS,
                      std::vector<TimedSample>& out) {
  if (characteristic < 0 || characteristic >= kRotation)
    throw std::invalid_argument("EmgTimeline: characteristic index must be 0..3");

  if (!m_started) {
    m_started = true;
    m_firstArrivalS = arrivalS;
  } else {
    const double silenceS = arrivalS - m_lastArrivalS;
    // Notifications the clock says fell between the last one and this one.
    const double byClock = silenceS / kNotificationPeriodS - 1.0;
    long long lost = 0;
    if (m_interrupted) {
      // After a reconnect the rotation restarts anywhere: only the clock counts.
      lost = std::max(0LL, std::llround(byClock));
    } else {
      lost = (characteristic - m_lastCharacteristic - 1 + 2 * kRotation) % kRotation;
      if (silenceS > kLongSilenceS)
        lost += kRotation * std::max(0LL, std::llround((byClock - lost) / kRotation));
    }
    skip(lost * kSamplesPerNotification);
  }
  m_interrupted = false;
  m_lastArrivalS = arrivalS;
  m_lastCharacteristic = characteristic;

  for (const EmgSample& channels : packet.samples) out.push_back(TimedSample{m_next++, channels});
  m_received += kSamplesPerNotification;
}

void EmgTimeline::markInterruption() { m_interrupted = true; }

void EmgTimeline::skip(std::int64_t samples) {
  if (samples <= 0) return;
  m_gaps.push_back(SampleGap{m_next, samples});
  m_missing += samples;
  m_next += samples;
}

void EmgTimeline::endLost(double endS) {
  if (!m_started || m_ended) return;
  m_ended = true;
  m_endS = std::max(endS, m_lastArrivalS);
  skip(samplesExpected(m_endS) - m_next);
  m_interrupted = true;  // anything later is placed by the clock
}

std::int64_t EmgTimeline::samplesExpected(double nowS) const {
  if (!m_started) return 0;
  if (m_ended) nowS = std::min(nowS, m_endS);
  const double elapsedS = std::max(0.0, nowS - m_firstArrivalS);
  return kSamplesPerNotification +
         static_cast<std::int64_t>(std::floor(elapsedS * kEmgSampleRateHz));
}

double EmgTimeline::sampleRateHz(double nowS) const {
  const double elapsedS = nowS - m_firstArrivalS;
  if (!m_started || m_received <= kSamplesPerNotification || elapsedS <= 0.0) return 0.0;
  // The first notification's samples mark time zero; the rest arrived over elapsedS.
  return static_cast<double>(m_received - kSamplesPerNotification) / elapsedS;
}

}  // namespace acrl::myo
