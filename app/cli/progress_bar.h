#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace acrl::cli {

/// A progress bar on stderr. On a terminal it redraws one line; otherwise (a log file, CI) it
/// prints a line at every tenth of the way, so logs stay short.
///
/// Not thread-safe: the caller serialises update(), as runBatch() does for its progress callback.
class ProgressBar {
 public:
  ProgressBar(std::string label, std::FILE* stream = stderr);
  /// Reports `done` of `total` items.
  void update(int done, int total);
  /// Ends the line, if the bar drew one.
  void finish();

 private:
  std::string m_label;
  std::FILE* m_stream;
  bool m_terminal;
  bool m_drawn = false;  ///< the terminal's line holds the bar
  int m_lastTenth = -1;
  std::chrono::steady_clock::time_point m_start;
};

}  // namespace acrl::cli
