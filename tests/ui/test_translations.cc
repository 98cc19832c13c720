// The built-in translations: French and German load and translate the window's strings;
// English needs none; an unknown language is refused.
#include <QFontMetrics>
#include <QPushButton>
#include <QtTest>

#include "ui/feedback_pad/feedback_pad.h"
#include "ui/i18n/translations.h"

class TranslationsTest : public QObject {
  Q_OBJECT

 private slots:
  void englishNeedsNoTranslation() {
    QVERIFY(acrl::ui::installTranslations("en"));
    acrl::ui::FeedbackPad pad;
    QCOMPARE(pad.rewardButton()->text(), QString("REWARD"));
  }

  void anUnknownLanguageIsRefused() { QVERIFY(!acrl::ui::installTranslations("xx")); }

  void frenchTranslatesTheButtons() {
    QVERIFY(acrl::ui::installTranslations("fr"));
    acrl::ui::FeedbackPad pad;
    QCOMPARE(pad.rewardButton()->text(), QString::fromUtf8("RÉCOMPENSE"));
    QCOMPARE(pad.punishButton()->text(), QString("PUNITION"));
  }

  void germanTranslatesTheButtons() {
    QVERIFY(acrl::ui::installTranslations("de"));  // installed last, so it wins
    acrl::ui::FeedbackPad pad;
    QCOMPARE(pad.rewardButton()->text(), QString("BELOHNUNG"));
    QCOMPARE(pad.punishButton()->text(), QString("BESTRAFUNG"));
  }

  // "RÉCOMPENSE" at 28 pt is wider than a REWARD button of the main window (it read
  // "ÉCOMPENS"): the labels shrink to fit, in every language, and stay as large as fits.
  // (Translations stay installed from the tests above: English is first, German wins last.)
  void theButtonLabelsFitTheirButtonsInEveryLanguage() {
    for (const char* language : {"en", "fr", "de"}) {
      QVERIFY(acrl::ui::installTranslations(language));
      for (int width : {540, 360}) {
        acrl::ui::FeedbackPad pad;
        pad.resize(width, 140);
        pad.show();
        QVERIFY(QTest::qWaitForWindowExposed(&pad));
        for (QPushButton* b : {pad.rewardButton(), pad.punishButton()}) {
          const int text = QFontMetrics(b->font()).horizontalAdvance(b->text());
          const int room = b->width() - 2 * (12 + 6);  // padding and rim, from the style sheet
          QVERIFY2(text <= room, qPrintable(QString("%1 at %2 px: %3 px of text in %4 px")
                                                .arg(b->text())
                                                .arg(width)
                                                .arg(text)
                                                .arg(room)));
        }
        // and no smaller than needed: one point more and a label would not fit
        QFont larger = pad.rewardButton()->font();
        if (larger.pointSize() < 28) {
          larger.setPointSize(larger.pointSize() + 1);
          const QFontMetrics metrics(larger);
          const int widest = std::max(metrics.horizontalAdvance(pad.rewardButton()->text()),
                                      metrics.horizontalAdvance(pad.punishButton()->text()));
          QVERIFY(widest > (pad.width() - 24) / 2 - 2 * (12 + 6) - 8);
        }
      }
    }
  }
};

QTEST_MAIN(TranslationsTest)
#include "test_translations.moc"
