#include "app/cli/progress_bar.h"

#include <unistd.h>

namespace acrl::cli {

ProgressBar::ProgressBar(std::string label, std::FILE* stream)
    : m_label(std::move(label)),
      m_stream(stream),
      m_terminal(isatty(fileno(stream)) == 1),
      m_start(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done, int total) {
  if (total <= 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double fraction = static_cast<double>(done) / total;
  const double eta = done > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (m_terminal) {
    m_drawn = true;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::fprintf(m_stream, "\r%s [%s] %d/%d  %.1f s, %.0f s left ", m_label.c_str(), bar.c_str(),
                 done, total, elapsed, eta);
  } else {
    const int tenth = static_cast<int>(fraction * 10);
    if (tenth == m_lastTenth) return;
    m_lastTenth = tenth;
    std::fprintf(m_stream, "%s: %d/%d (%d%%)  %.1f s\n", m_label.c_str(), done, total,
                 static_cast<int>(fraction * 100), elapsed);
  }
  std::fflush(m_stream);
}

void ProgressBar::finish() {
  if (m_drawn) std::fprintf(m_stream, "\n");  // a bar never drawn leaves no blank line
  m_drawn = false;
  std::fflush(m_stream);
}

}  // namespace acrl::cli
