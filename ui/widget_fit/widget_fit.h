#pragma once

#include <QStringList>

class QWidget;

namespace acrl {
namespace ui {

/// What a reader of a window would find cut, read from its widgets as laid out: every visible
/// QLabel, QAbstractButton, QGroupBox title and QTabBar tab whose text, measured with
/// QFontMetrics in the widget's font (word wrap taken into account, a mnemonic's '&' left out),
/// needs more than the widget's contents rect (the style's, padding and indicators included),
/// or whose widget lies partly outside its window. A label elided on purpose keeps its whole
/// wording in figure_style::kFullTextProperty and counts as fitting. Each problem is one line
/// naming the widget (its object name or class) and the text; none means every text reads.
/// The windows' fit test runs it in every language at every size the application uses.
QStringList cutTexts(const QWidget& window);

}  // namespace ui
}  // namespace acrl
