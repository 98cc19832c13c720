#include "ui/widget_fit/widget_fit.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QCheckBox>
#include <QFontMetrics>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QStyle>
#include <QStyleOption>
#include <QTabBar>
#include <QTextDocument>
#include <QToolButton>

#include "ui/figures/figure_style.h"

namespace acrl {
namespace ui {
namespace {

QString name(const QWidget& w) {
  return w.objectName().isEmpty() ? QString::fromLatin1(w.metaObject()->className())
                                  : w.objectName();
}

QString problem(const QWidget& w, const QString& text, const QString& why) {
  QString shown = text;
  shown.replace(QLatin1Char('\n'), QLatin1Char(' '));
  return QStringLiteral("%1 \"%2\": %3").arg(name(w), shown, why);
}

// The text as drawn: a mnemonic's '&' is not ("&&" is one '&').
QString drawn(QString text) {
  text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
  text.remove(QLatin1Char('&'));
  text.replace(QLatin1Char('\x01'), QLatin1Char('&'));
  return text;
}

// The widest line of `text`, one line per '\n'.
int widestLine(const QFontMetrics& metrics, const QString& text) {
  int widest = 0;
  for (const QString& line : text.split(QLatin1Char('\n')))
    widest = std::max(widest, metrics.horizontalAdvance(line));
  return widest;
}

// Inside a scroll area's viewport a widget may lie outside its window: the reader scrolls.
bool scrolled(const QWidget& w) {
  for (const QWidget* p = w.parentWidget(); p; p = p->parentWidget())
    if (qobject_cast<const QAbstractScrollArea*>(p)) return true;
  return false;
}

void checkLabel(const QLabel& label, QStringList& out) {
  QString text = label.text();
  if (text.isEmpty() || label.property(figure_style::kFullTextProperty).isValid()) return;
  if (Qt::mightBeRichText(text)) {
    QTextDocument doc;
    doc.setHtml(text);
    text = doc.toPlainText();
  } else if (label.buddy()) {
    text = drawn(text);  // a buddy's label draws its mnemonic's '&' as an underline
  }
  const QFontMetrics metrics(label.font());
  const int indent = label.indent() < 0 ? 0 : label.indent();
  const QRect room = label.contentsRect().adjusted(label.margin() + indent, label.margin(),
                                                   -label.margin(), -label.margin());
  if (label.wordWrap()) {
    // the longest word must fit a line, and the wrapped lines the height
    for (const QString& word : text.split(QRegularExpression(QStringLiteral("\\s+"))))
      if (metrics.horizontalAdvance(word) > room.width()) {
        out << problem(label, text,
                       QStringLiteral("the word \"%1\" needs %2 px of %3")
                           .arg(word)
                           .arg(metrics.horizontalAdvance(word))
                           .arg(room.width()));
        return;
      }
    const QRect needed = metrics.boundingRect(QRect(0, 0, room.width(), 1 << 20),
                                              Qt::TextWordWrap | label.alignment(), text);
    // QLabel lays wrapped lines out without the last line's leading: a pixel's slack
    if (needed.height() > room.height() + std::max(1, metrics.leading()))
      out << problem(
          label, text,
          QStringLiteral("wrapped, %1 px high in %2").arg(needed.height()).arg(room.height()));
    return;
  }
  const int width = widestLine(metrics, text);
  const int height = metrics.height() * int(text.count(QLatin1Char('\n')) + 1);
  if (width > room.width() || height > room.height())
    out << problem(label, text,
                   QStringLiteral("%1x%2 px of text in %3x%4")
                       .arg(width)
                       .arg(height)
                       .arg(room.width())
                       .arg(room.height()));
}

void checkButton(const QAbstractButton& button, QStringList& out) {
  const QString text = drawn(button.text());
  if (text.isEmpty()) return;
  const QFontMetrics metrics(button.font());
  int needed = widestLine(metrics, text);
  if (!button.icon().isNull()) needed += button.iconSize().width() + 4;
  QStyleOptionButton option;
  option.initFrom(&button);
  option.text = button.text();
  option.icon = button.icon();
  option.iconSize = button.iconSize();
  QRect room;
  if (qobject_cast<const QCheckBox*>(&button))
    room = button.style()->subElementRect(QStyle::SE_CheckBoxContents, &option, &button);
  else if (qobject_cast<const QRadioButton*>(&button))
    room = button.style()->subElementRect(QStyle::SE_RadioButtonContents, &option, &button);
  else if (qobject_cast<const QPushButton*>(&button))
    room = button.style()->subElementRect(QStyle::SE_PushButtonContents, &option, &button);
  else  // a tool button: its size hint is what its text and icon need
    room = QRect(0, 0, button.width() - (button.sizeHint().width() - needed), button.height());
  const int high = metrics.height() * int(text.count(QLatin1Char('\n')) + 1);
  if (needed > room.width() || high > room.height())
    out << problem(button, text,
                   QStringLiteral("%1x%2 px of text in %3x%4")
                       .arg(needed)
                       .arg(high)
                       .arg(room.width())
                       .arg(room.height()));
}

void checkGroupBox(const QGroupBox& box, QStringList& out) {
  const QString text = drawn(box.title());
  if (text.isEmpty()) return;
  QStyleOptionGroupBox option;
  option.initFrom(&box);
  option.text = box.title();
  option.lineWidth = 1;
  option.subControls = QStyle::SC_GroupBoxLabel | QStyle::SC_GroupBoxFrame;
  if (box.isCheckable()) option.subControls |= QStyle::SC_GroupBoxCheckBox;
  const QRect label =
      box.style()->subControlRect(QStyle::CC_GroupBox, &option, QStyle::SC_GroupBoxLabel, &box);
  const int needed = QFontMetrics(box.font()).horizontalAdvance(text);
  if (needed > label.width() || label.right() > box.rect().right())
    out << problem(
        box, text,
        QStringLiteral("a title of %1 px in a box %2 px wide").arg(needed).arg(box.width()));
}

void checkTabs(const QTabBar& bar, QStringList& out) {
  const int space = bar.style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, &bar);
  const QFontMetrics metrics(bar.font());
  for (int i = 0; i < bar.count(); ++i) {
    const QString text = drawn(bar.tabText(i));
    const QRect tab = bar.tabRect(i);
    const int needed = metrics.horizontalAdvance(text) + space / 2;
    if (needed > tab.width() || !bar.rect().contains(tab))
      out << problem(bar, text,
                     QStringLiteral("tab %1: %2 px of text in a tab %3 px wide of a bar %4 px")
                         .arg(i)
                         .arg(needed)
                         .arg(tab.width())
                         .arg(bar.width()));
  }
}

}  // namespace

QStringList cutTexts(const QWidget& window) {
  QStringList out;
  const QRect frame = window.rect();
  for (const QWidget* w : window.findChildren<QWidget*>()) {
    if (!w->isVisibleTo(&window) || w->window() != &window) continue;
    if (!scrolled(*w)) {
      const QRect inWindow(w->mapTo(&window, QPoint(0, 0)), w->size());
      if (!frame.contains(inWindow) && !w->size().isEmpty())
        out << problem(*w, QString(),
                       QStringLiteral("lies outside its window (%1,%2 %3x%4 in %5x%6)")
                           .arg(inWindow.x())
                           .arg(inWindow.y())
                           .arg(inWindow.width())
                           .arg(inWindow.height())
                           .arg(frame.width())
                           .arg(frame.height()));
    }
    if (const auto* label = qobject_cast<const QLabel*>(w))
      checkLabel(*label, out);
    else if (const auto* button = qobject_cast<const QAbstractButton*>(w))
      checkButton(*button, out);
    else if (const auto* box = qobject_cast<const QGroupBox*>(w))
      checkGroupBox(*box, out);
    else if (const auto* bar = qobject_cast<const QTabBar*>(w))
      checkTabs(*bar, out);
  }
  return out;
}

}  // namespace ui
}  // namespace acrl
