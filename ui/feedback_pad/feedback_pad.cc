#include "ui/feedback_pad/feedback_pad.h"

#include <QColor>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <algorithm>
#include <chrono>

#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {
namespace {

constexpr int kFlashMs = 150;
constexpr int kLargestPt = 28;  // the label's size where the button is wide enough
constexpr int kSmallestPt = 10;
constexpr int kInsetPx = 2 * (12 + 6) + 8;  // padding and rim on both sides, and a margin

QString buttonStyle(const QColor& base, bool lit, int fontPt) {
  // lit, the flash: a pale face in the button's colour, with the label and a thick rim in it
  const QString face = lit ? base.lighter(185).name() : base.name();
  const QString text = lit ? base.darker(130).name() : QString("white");
  const QString rim =
      lit ? QString("6px solid %1").arg(base.name()) : QString("6px solid transparent");
  return QString(
             "QPushButton { background: %1; color: %2; border-radius: 14px; border: %3; "
             "font-size: %4pt; font-weight: bold; padding: 12px; }"
             "QPushButton:disabled { background: #9e9e9e; color: #eeeeee; }")
      .arg(face, text, rim)
      .arg(fontPt);
}

}  // namespace

FeedbackPad::FeedbackPad(QWidget* parent)
    : QWidget(parent),
      m_reward(new QPushButton(tr("REWARD"), this)),
      m_punish(new QPushButton(tr("PUNISH"), this)),
      m_rewardKey(new QShortcut(defaultRewardKey(), this)),
      m_punishKey(new QShortcut(defaultPunishKey(), this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(24);
  for (QPushButton* b : {m_reward, m_punish}) {
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    b->setMinimumSize(160, 90);
    b->setFocusPolicy(Qt::NoFocus);  // the keys are shortcuts, never a focused button's Space
    layout->addWidget(b, 1);
  }
  m_reward->setObjectName("rewardButton");
  m_punish->setObjectName("punishButton");
  // down, not clicked: a press counts when the button goes down
  connect(m_reward, &QPushButton::pressed, this, [this] { fire(Button::kReward); });
  connect(m_punish, &QPushButton::pressed, this, [this] { fire(Button::kPunish); });
  for (QShortcut* s : {m_rewardKey, m_punishKey}) {
    s->setContext(Qt::WindowShortcut);
    s->setAutoRepeat(false);  // holding a key is one press
  }
  connect(m_rewardKey, &QShortcut::activated, this, [this] {
    if (m_reward->isEnabled()) fire(Button::kReward);
  });
  connect(m_punishKey, &QShortcut::activated, this, [this] {
    if (m_punish->isEnabled()) fire(Button::kPunish);
  });
  for (QTimer* t : {&m_rewardFlash, &m_punishFlash}) {
    t->setSingleShot(true);
    t->setInterval(kFlashMs);
    connect(t, &QTimer::timeout, this, &FeedbackPad::restyle);
  }
  setShortcuts(defaultRewardKey(), defaultPunishKey());
  restyle();
}

void FeedbackPad::setShortcuts(const QKeySequence& reward, const QKeySequence& punish) {
  m_rewardKey->setKey(reward);
  m_punishKey->setKey(punish);
  m_reward->setToolTip(
      tr("Reward the robot (+). Shortcut: %1").arg(reward.toString(QKeySequence::NativeText)));
  m_punish->setToolTip(
      tr("Punish the robot (−). Shortcut: %1").arg(punish.toString(QKeySequence::NativeText)));
  // a screen reader says what the button does and its key, as the tooltip shows them
  m_reward->setAccessibleDescription(m_reward->toolTip());
  m_punish->setAccessibleDescription(m_punish->toolTip());
}

void FeedbackPad::setFeedbackEnabled(bool enabled, const QString& why) {
  m_reward->setEnabled(enabled);
  m_punish->setEnabled(enabled);
  m_rewardKey->setEnabled(enabled);
  m_punishKey->setEnabled(enabled);
  setToolTip(enabled ? QString() : why);
}

void FeedbackPad::flash(Button button) {
  (button == Button::kReward ? m_rewardFlash : m_punishFlash).start();
  restyle();
}

bool FeedbackPad::isLit(Button button) const {
  return (button == Button::kReward ? m_rewardFlash : m_punishFlash).isActive();
}

void FeedbackPad::fire(Button button) {
  const qint64 now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                         std::chrono::steady_clock::now().time_since_epoch())
                         .count();
  emit pressed(button, now);
}

int FeedbackPad::labelPointSize() const {
  // the largest bold size at which both labels (in any language) fit their buttons' width and
  // height
  QFont font = m_reward->font();
  font.setBold(true);
  // from the pad's width: its resize reaches the buttons only after this
  const int room = (width() - layout()->spacing()) / 2 - kInsetPx;
  const int roomHigh = height() - kInsetPx;  // the buttons take the pad's height
  for (int pt = kLargestPt; pt > kSmallestPt; --pt) {
    font.setPointSize(pt);
    const QFontMetrics metrics(font);
    if (std::max(metrics.horizontalAdvance(m_reward->text()),
                 metrics.horizontalAdvance(m_punish->text())) <= room &&
        metrics.height() <= roomHigh)
      return pt;
  }
  return kSmallestPt;
}

void FeedbackPad::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  restyle();
}

void FeedbackPad::restyle() {
  const int pt = labelPointSize();
  // green and red in a light and a dark theme alike: their meaning is the colour
  m_reward->setStyleSheet(buttonStyle(theme::rewardFace(), m_rewardFlash.isActive(), pt));
  m_punish->setStyleSheet(buttonStyle(theme::punishFace(), m_punishFlash.isActive(), pt));
}

}  // namespace ui
}  // namespace acrl
