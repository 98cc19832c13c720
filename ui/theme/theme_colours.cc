#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace theme {
namespace {

// Material Design's 800/900 shades on a light window, their 200 shades on a dark one: each
// keeps a contrast above 4.5:1 (WCAG AA) against the window of its theme.
QColor pick(const QPalette& palette, const char* onLight, const char* onDark) {
  return QColor(isDark(palette) ? onDark : onLight);
}

}  // namespace

bool isDark(const QPalette& palette) {
  return palette.color(QPalette::Window).lightness() <
         palette.color(QPalette::WindowText).lightness();
}

QColor alert(const QPalette& palette) { return pick(palette, "#c62828", "#ef9a9a"); }
QColor caution(const QPalette& palette) { return pick(palette, "#6d4c00", "#ffcc80"); }
QColor good(const QPalette& palette) { return pick(palette, "#1b5e20", "#a5d6a7"); }
QColor instruction(const QPalette& palette) { return pick(palette, "#1565c0", "#90caf9"); }
QColor quiet(const QPalette& palette) { return pick(palette, "#455a64", "#b0bec5"); }
QColor rewardFace() { return QColor("#2e7d32"); }
QColor punishFace() { return QColor("#c62828"); }

QString textStyle(const QColor& colour) { return QStringLiteral("color: %1;").arg(colour.name()); }

}  // namespace theme
}  // namespace ui
}  // namespace acrl
