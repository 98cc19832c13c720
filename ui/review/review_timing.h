#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace acrl {
namespace ui {

/// How long opening a study database keeps the reviewer waiting: with the environment variable
/// ACRL_REVIEW_TIMING set, prints to stderr the milliseconds from openDatabase() to the run list
/// on screen and to the analyses on screen, and the longest the GUI thread was busy meanwhile
/// (docs/design.md, "Thread contracts": nothing on the GUI thread longer than a frame). With
/// ACRL_REVIEW_TIMING=exit the application quits once the analyses are shown, for scripts.
class ReviewTiming : public QObject {
  Q_OBJECT

 public:
  explicit ReviewTiming(QObject* parent = nullptr);

  /// An opening starts: the clock and the busy-thread probe start.
  void start();
  /// The run list is filled; it is reported at the next turn of the event loop, once drawn.
  void runListFilled();
  /// The analyses are drawn (or cannot be): the report ends.
  void analysesDrawn();

 private:
  void report(const char* what);

  bool m_enabled = false;
  QElapsedTimer m_clock;
  QTimer m_probe;
  qint64 m_lastTick = 0;
  qint64 m_longestStall = 0;
};

}  // namespace ui
}  // namespace acrl
