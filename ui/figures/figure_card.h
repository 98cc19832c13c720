#pragma once

#include <QWidget>

#include "ui/figures/figure_list.h"

class QCustomPlot;
class QAction;
class QToolButton;

namespace acrl::ui {

/// One study figure in a window: the plot, redrawn at each new size so that its text fits,
/// and a small tool button (and the context menu) to open it large or save it as PNG, PDF or
/// SVG (docs/design.md, "Figures").
class FigureCard : public QWidget {
  Q_OBJECT

 public:
  using Draw = FigureDraw;
  /// The smallest the plot gets: smaller, the figure's text no longer fits.
  static constexpr int kMinimumWidth = 360;
  static constexpr int kMinimumHeight = 250;
  /// The large dialog's first size; it can be resized, and the figure is redrawn to it.
  static constexpr int kLargeWidth = 1200;
  static constexpr int kLargeHeight = 800;

  /// `canOpenLarge` false: the card in the large dialog, which offers only saving.
  explicit FigureCard(QWidget* parent = nullptr, bool canOpenLarge = true);

  /// Shows the figure `draw` draws, now and at every new size; `fileStem` names the file
  /// Save as… proposes.
  void setFigure(Draw draw, const QString& fileStem = QString());
  QCustomPlot* plot() const { return m_plot; }
  /// A resizable dialog with the figure drawn at its size.
  void openLarge();
  /// Draws the figure at the report's size and writes it to `path`, PNG, PDF or SVG by its
  /// suffix, under a temporary name renamed once whole. False, with lastError() saying why,
  /// when nothing could be written (nothing is then left under `path`).
  bool saveAs(const QString& path);
  QString lastError() const { return m_error; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void redraw();
  void chooseFile();

  QCustomPlot* m_plot;
  QToolButton* m_button;
  QAction* m_large;
  QAction* m_save;
  Draw m_draw;
  QString m_stem;
  QString m_error;
};

}  // namespace acrl::ui
