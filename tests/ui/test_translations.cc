// The built-in translations: French and German load and translate the window's strings;
// English needs none; an unknown language is refused.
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
};

QTEST_MAIN(TranslationsTest)
#include "test_translations.moc"
