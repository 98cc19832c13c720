#pragma once

#include <QComboBox>
#include <QLabel>
#include <QTabWidget>
#include <QTextBrowser>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

class QCustomPlot;
class QScrollArea;

namespace acrl {
namespace ui {

class FigureCard;
struct StudyAnalyses;

/// The analyses of one study of the file: the study's figures (figure_list.h) in a grid of
/// three columns, two rows to the view and the rest a scroll below, and the statistics, in two
/// tabs, with a study chooser. Each figure is a FigureCard: redrawn at its cell's size, and
/// opened large or saved (PNG, PDF, SVG) from its menu. The analyses are computed elsewhere
/// (ReviewLoader); until they arrive the pane says "Computing…", and the figures are drawn one per
/// turn of the event loop, so that the window stays responsive.
///
/// GUI thread only.
class AnalysesPane : public QWidget {
  Q_OBJECT

 public:
  explicit AnalysesPane(QWidget* parent = nullptr);

  /// The studies to choose from (id and name); the first is chosen.
  void setStudies(const std::vector<std::pair<std::int64_t, QString>>& studies);
  /// The chosen study's id, or 0.
  std::int64_t currentStudy() const;
  /// Clears the figures and says the analyses are being computed.
  void showComputing();
  /// Draws `analyses`; `drawn` is emitted once the last figure is drawn.
  void present(std::shared_ptr<const StudyAnalyses> analyses);
  /// Says why the study cannot be analysed.
  void showError(const QString& why);

  /// True once analyses (or why there are none) are shown, and not computing.
  bool ready() const { return m_ready; }
  /// The figures' plots, in studyFigures() order.
  std::vector<QCustomPlot*> figures() const;
  const std::vector<FigureCard*>& cards() const { return m_cards; }
  QTextBrowser* statistics() const { return m_statistics; }
  QString statisticsText() const { return m_statistics->toPlainText(); }
  QTabWidget* tabs() const { return m_tabs; }

 signals:
  /// The reviewer chose another study.
  void studyChosen(qint64 studyId);
  /// The analyses (or the reason there are none) are on screen.
  void drawn();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* buildFigures();
  void clearFigures();
  void drawFigure(std::size_t index);
  void openLink(const QUrl& url);

  QComboBox* m_studyBox;
  QLabel* m_state;
  QTabWidget* m_tabs;
  QScrollArea* m_scroll = nullptr;
  QWidget* m_grid = nullptr;
  std::vector<FigureCard*> m_cards;
  QTextBrowser* m_statistics;
  std::shared_ptr<const StudyAnalyses> m_analyses;
  int m_drawing = 0;  // counts show() calls: a figure queued for an earlier one is not drawn
  bool m_ready = false;
};

}  // namespace ui
}  // namespace acrl
