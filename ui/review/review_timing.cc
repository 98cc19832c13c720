#include "ui/review/review_timing.h"

#include <QCoreApplication>
#include <algorithm>
#include <cstdio>

namespace acrl {
namespace ui {

ReviewTiming::ReviewTiming(QObject* parent)
    : QObject(parent), m_enabled(qEnvironmentVariableIsSet("ACRL_REVIEW_TIMING")) {
  // a tick every millisecond: the gap between two ticks is how long the GUI thread was busy
  m_probe.setInterval(1);
  m_probe.setTimerType(Qt::PreciseTimer);
  connect(&m_probe, &QTimer::timeout, this, [this] {
    const qint64 now = m_clock.elapsed();
    m_longestStall = std::max(m_longestStall, now - m_lastTick);
    m_lastTick = now;
  });
}

void ReviewTiming::start() {
  if (!m_enabled) return;
  m_clock.start();
  m_lastTick = 0;
  m_longestStall = 0;
  m_probe.start();
}

void ReviewTiming::runListFilled() {
  if (!m_enabled || !m_clock.isValid()) return;
  QTimer::singleShot(0, this, [this] { report("run list shown"); });
}

void ReviewTiming::analysesDrawn() {
  if (!m_enabled || !m_clock.isValid()) return;
  QTimer::singleShot(0, this, [this] {
    report("analyses shown");
    m_probe.stop();
    std::fprintf(stderr, "review timing: longest GUI-thread stall %lld ms\n",
                 static_cast<long long>(std::max(m_longestStall, m_clock.elapsed() - m_lastTick)));
    if (qEnvironmentVariable("ACRL_REVIEW_TIMING") == "exit") QCoreApplication::quit();
  });
}

void ReviewTiming::report(const char* what) {
  std::fprintf(stderr, "review timing: %s after %lld ms\n", what,
               static_cast<long long>(m_clock.elapsed()));
}

}  // namespace ui
}  // namespace acrl
