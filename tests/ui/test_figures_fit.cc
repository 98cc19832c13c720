// The study figures read at every size they are shown at (a cell of the review's analyses grid
// in a 1280×720 and a 1920×1080 window, the large dialog, the report's page) and in every
// language: the layout check finds no cut, elided or overlapping text, no legend over the data
// and no two legend entries of one colour. And the figure card opens large and saves whole files.
#include <qcustomplot.h>

#include <QDialog>
#include <QGridLayout>
#include <QPainter>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTranslator>
#include <QtTest>

#include "app/cli/commands.h"
#include "core/analysis/figure_data.h"
#include "core/analysis/study_loader.h"
#include "core/store/study_database.h"
#include "ui/figures/figure_card.h"
#include "ui/figures/figure_export.h"
#include "ui/figures/figure_layout.h"
#include "ui/figures/figure_list.h"
#include "ui/figures/figure_style.h"
#include "ui/figures/study_figures.h"
#include "ui/i18n/translations.h"

using namespace acrl;

namespace {

// A demo study as `acrl-cli demo-study` makes it: simulated participants through C, C+F and F,
// and `seeds` runs each of sim(C+F) and sim(C).
analysis::StudyData demoStudy(const QString& path, int participants, int seeds) {
  const int made =
      cli::demoStudyCommand({"--db", path.toStdString(), "--participants",
                             std::to_string(participants), "--seeds", std::to_string(seeds)});
  if (made != 0) throw std::runtime_error("acrl-cli demo-study failed");
  const store::StudyDatabase db(path.toStdString(), store::StudyDatabase::OpenFor::kReading);
  return analysis::loadStudy(db, db.studies().front().id);
}

// The sizes a figure is drawn at: the smallest a figure card lets its plot be, a grid cell of the
// analyses pane (3 × 2 figures) in a 1280×720 and a 1920×1080 window, the large dialog less its
// margins, the report's page.
const QList<QSize> kSizes = {
    QSize(ui::FigureCard::kMinimumWidth, ui::FigureCard::kMinimumHeight), QSize(410, 290),
    QSize(630, 470), QSize(ui::FigureCard::kLargeWidth - 22, ui::FigureCard::kLargeHeight - 22),
    QSize(ui::kFigureWidth, ui::kFigureHeight)};

}  // namespace

class FiguresFitTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;
  std::vector<ui::StudyFigure> m_three, m_one, m_many;

  // Every problem of every figure of both studies at every size, each line naming where.
  QStringList problems(const QString& language) {
    QStringList out;
    for (const auto* figures : {&m_three, &m_one, &m_many})
      for (const QSize& size : kSizes) {
        const QString where = QStringLiteral("%1 %2p %3×%4")
                                  .arg(language)
                                  .arg(figures == &m_three ? 3
                                       : figures == &m_one ? 1
                                                           : 10)
                                  .arg(size.width())
                                  .arg(size.height());
        QImage grid(size.width() * 3, size.height() * 3, QImage::Format_RGB32);
        grid.fill(Qt::white);
        QPainter painter(&grid);
        for (std::size_t i = 0; i < figures->size(); ++i) {
          QCustomPlot plot;
          plot.resize(size);
          (*figures)[i].draw(plot);
          plot.setViewport(plot.rect());  // as a shown plot's resize sets it
          plot.replot();
          for (const QString& p : ui::figureLayoutProblems(plot))
            out << QStringLiteral("%1 %2: %3").arg(where, (*figures)[i].stem, p);
          painter.drawPixmap(size.width() * static_cast<int>(i % 3),
                             size.height() * static_cast<int>(i / 3), plot.toPixmap());
        }
        // ACRL_FIGURES_DIR=DIR keeps the figures as the analyses grid shows them
        if (const QString dir = qEnvironmentVariable("ACRL_FIGURES_DIR"); !dir.isEmpty())
          grid.save(QStringLiteral("%1/%2.png").arg(dir, QString(where).replace(' ', '-')));
      }
    return out;
  }

  void checkLanguage(const QString& language) {
    QVERIFY(ui::installTranslations(language));
    const QStringList found = problems(language);
    QVERIFY2(found.isEmpty(), qPrintable(QStringLiteral("%1 problems:\n").arg(found.size()) +
                                         found.mid(0, 40).join(QLatin1Char('\n'))));
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_three = ui::studyFigures(demoStudy(m_dir.filePath("three.sqlite"), 3, 10));
    m_one = ui::studyFigures(demoStudy(m_dir.filePath("one.sqlite"), 1, 3));
    // more participants than the legend lists one by one
    m_many = ui::studyFigures(demoStudy(m_dir.filePath("many.sqlite"), 10, 2));
    QCOMPARE(m_three.size(), ui::kStudyFigureCount);
    QCOMPARE(m_three.size(), std::size_t{7});
  }
  // Each test starts in English: the translators a language test installed are removed.
  void init() {
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(t);
      delete t;
    }
  }

  void everyFigureFitsInEnglish() { checkLanguage(QStringLiteral("en")); }
  void everyFigureFitsInFrench() { checkLanguage(QStringLiteral("fr")); }
  void everyFigureFitsInGerman() { checkLanguage(QStringLiteral("de")); }

  // A batch folder has no participants: Fig. 2 then draws one band per simulated condition,
  // and each has its own colour.
  void simulatedBandsHaveTheirOwnColours() {
    analysis::EmgWindow data;
    data.ideal.assign(800, 0.0);
    std::fill(data.ideal.begin() + 400, data.ideal.end(), 1.0);
    for (const char* code : {"simCF", "simC"}) {
      std::vector<double> low = data.ideal, high = data.ideal;
      for (double& v : low) v -= 0.05;
      for (double& v : high) v += 0.05;
      data.bands.push_back({code, 30, data.ideal, low, high});
    }
    QCustomPlot plot;
    plot.resize(630, 470);
    ui::StudyFigures::emgWindow(plot, data);
    const QStringList found = ui::figureLayoutProblems(plot);
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    QVERIFY(plot.axisRect()->axis(QCPAxis::atLeft)->label().contains(QStringLiteral("runs")));
  }

  // Fig. 2's spread: per condition a median line over a filled band between the quartiles.
  void theEmgFigureDrawsEachConditionsBand() {
    QCustomPlot plot;
    plot.resize(ui::kFigureWidth, ui::kFigureHeight);
    m_three[1].draw(plot);
    int filled = 0;
    for (int i = 0; i < plot.graphCount(); ++i)
      if (plot.graph(i)->channelFillGraph()) ++filled;
    QCOMPARE(filled, 2);  // C and C+F
  }

  // Figs. 3 and 6 show rewards and punishments apart, each with its legend entry; Fig. 3 names
  // the one window of one run it shows.
  void theFeedbackFiguresShowRewardsAndPunishmentsApart() {
    QVERIFY(ui::installTranslations(QStringLiteral("en")));
    const auto names = [](QCustomPlot& plot) {
      QStringList out;
      for (int i = 0; i < plot.plottableCount(); ++i) {
        QCPAbstractPlottable* p = plot.plottable(i);
        const QVariant full = p->property(ui::figure_style::kFullTextProperty);
        out << (full.isValid() ? full.toString() : p->name());
      }
      return out.join(QLatin1Char('|'));
    };
    QCustomPlot fig3;
    fig3.resize(ui::kFigureWidth, ui::kFigureHeight);
    m_three[2].draw(fig3);
    QVERIFY2(names(fig3).contains(QStringLiteral("rewards in this window")),
             qPrintable(names(fig3)));
    QVERIFY(names(fig3).contains(QStringLiteral("punishments")));
    QCPBars* rewards = nullptr;
    QCPBars* punishments = nullptr;
    for (int i = 0; i < fig3.plottableCount(); ++i)
      if (auto* bars = qobject_cast<QCPBars*>(fig3.plottable(i)))
        (bars->barBelow() ? punishments : rewards) = bars;
    QVERIFY(rewards && punishments);
    QCOMPARE(punishments->barBelow(), rewards);  // stacked on the rewards
    auto* title = qobject_cast<QCPTextElement*>(fig3.plotLayout()->element(0, 0));
    QVERIFY(title);
    const QVariant full = title->property(ui::figure_style::kFullTextProperty);
    const QString heading = full.isValid() ? full.toString() : title->text();
    QVERIFY2(heading.contains(QStringLiteral("window")) && heading.contains(QStringLiteral("C+F")),
             qPrintable(heading));

    QCustomPlot fig6;
    fig6.resize(ui::kFigureWidth, ui::kFigureHeight);
    m_three[5].draw(fig6);
    int boxes = 0;
    for (int i = 0; i < fig6.plottableCount(); ++i)
      boxes += qobject_cast<QCPStatisticalBox*>(fig6.plottable(i)) ? 1 : 0;
    QCOMPARE(boxes, 2);
    QVERIFY(names(fig6).contains(QStringLiteral("rewards")));
    QVERIFY(names(fig6).contains(QStringLiteral("punishments")));
  }

  // The feedback–MAE scatter: a point per participant in C+F and in F, ρ and p in the legend.
  void theScatterHasAPointPerParticipantAndNamesRho() {
    QVERIFY(ui::installTranslations(QStringLiteral("en")));
    QCustomPlot plot;
    plot.resize(ui::kFigureWidth, ui::kFigureHeight);
    m_three[6].draw(plot);
    QCOMPARE(plot.graphCount(), 2);
    for (int i = 0; i < plot.graphCount(); ++i) {
      QCOMPARE(plot.graph(i)->dataCount(), 3);
      QVERIFY2(plot.graph(i)->name().contains(QStringLiteral("ρ = ")),
               qPrintable(plot.graph(i)->name()));
    }
    const QStringList found = ui::figureLayoutProblems(plot);
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
  }

  // The check itself: what the figures used to show is found.
  void theCheckFindsCutOverlappingAndCoveredThings() {
    QCustomPlot plot;
    plot.resize(410, 290);
    plot.setViewport(plot.rect());
    plot.legend->setVisible(true);  // inside the data area, top right
    for (int g = 0; g < 2; ++g) {
      plot.addGraph()->setName(QStringLiteral("series %1").arg(g));
      plot.graph(g)->setPen(QPen(Qt::blue));  // both one colour
      for (int i = 0; i <= 10; ++i) plot.graph(g)->addData(i, i);
    }
    plot.xAxis->setRange(0, 10);
    plot.yAxis->setRange(0, 10);
    plot.yAxis->setLabel(
        QStringLiteral("a label far longer than the axis it belongs to, which is "
                       "short, so that it runs off both ends of the plot"));
    plot.xAxis->setLabel(QStringLiteral("shortened…"));
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    ticker->addTick(4.0, QStringLiteral("sim(C+F)"));
    ticker->addTick(4.3, QStringLiteral("sim(C)"));
    plot.xAxis->setTicker(ticker);
    plot.replot();
    const QString found = ui::figureLayoutProblems(plot).join(QLatin1Char('\n'));
    for (const char* expected :
         {"left axis label \"a label far", "is cut", "lies outside the plot",
          "bottom axis tick label \"sim(C+F)\" overlaps bottom axis tick label \"sim(C)\"",
          "the legend covers", "share one colour", "is elided and its whole text is kept nowhere"})
      QVERIFY2(found.contains(QLatin1String(expected)), qPrintable(expected + ("\n" + found)));
  }

  void theCardSavesWholeFilesOnly() {
    ui::FigureCard card;
    card.resize(410, 290);
    card.setFigure(m_three[3].draw, QStringLiteral("fig4"));
    QVERIFY(!card.accessibleName().isEmpty());
    QVERIFY(card.toolTip().startsWith(card.accessibleName()));
    const QDir dir(m_dir.path());
    for (const char* suffix : {"png", "pdf", "svg", "SVG"}) {
      const QString path = dir.filePath(QStringLiteral("fig4.%1").arg(suffix));
      QVERIFY2(card.saveAs(path), qPrintable(card.lastError()));
      QVERIFY(QFileInfo(path).size() > 1000);
    }
    QFile svg(dir.filePath("fig4.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(svg.readAll().contains("</svg>"));
    QVERIFY(!card.saveAs(dir.filePath("fig4.bmp")));
    QVERIFY(card.lastError().contains(".svg"));
    QVERIFY(!card.saveAs(dir.filePath("missing/fig4.png")));
    QVERIFY(!card.lastError().isEmpty());
    QVERIFY(!QFileInfo::exists(dir.filePath("missing/fig4.png")));
    QCOMPARE(QDir(m_dir.path()).entryList({"*.partial.*"}).size(), 0);
  }

  // The paper's six figures' cards in a 3 × 2 grid, as the analyses pane shows them (the scatter
  // is a scroll below), in a 1280×720 and a 1920×1080 window: each redraws at the size the grid
  // gives it, and reads.
  void cardsInAGridRedrawAtTheirSize() {
    for (const QSize& window : {QSize(1280, 720), QSize(1920, 1080)}) {
      QWidget pane;
      auto* grid = new QGridLayout(&pane);
      QList<ui::FigureCard*> cards;
      for (int i = 0; i < 6; ++i) {
        cards << new ui::FigureCard(&pane);
        grid->addWidget(cards.back(), i / 3, i % 3);
        cards.back()->setFigure(m_three[static_cast<std::size_t>(i)].draw);
      }
      pane.resize(window.width() - 20, window.height() - 120);  // less the tabs and the chooser
      pane.show();
      QVERIFY(QTest::qWaitForWindowExposed(&pane));
      for (ui::FigureCard* card : cards) {
        QVERIFY(card->plot()->width() > window.width() / 4);
        // drawn for this size: the title's font is the one the size gives
        auto* title = qobject_cast<QCPTextElement*>(card->plot()->plotLayout()->element(0, 0));
        QVERIFY(title);
        QCOMPARE(title->font().pointSizeF(),
                 ui::figure_style::font(*card->plot(), ui::figure_style::kTitlePt).pointSizeF());
        const QStringList found = ui::figureLayoutProblems(*card->plot());
        QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
      }
    }
  }

  void theCardOpensLargeAndOffersItsActions() {
    ui::FigureCard card;
    card.setFigure(m_three[2].draw);
    auto* button = card.findChild<QToolButton*>();
    QVERIFY(button);
    QVERIFY(!button->accessibleName().isEmpty());
    QCOMPARE(card.contextMenuPolicy(), Qt::ActionsContextMenu);
    QCOMPARE(card.actions().size(), 2);
    card.show();
    card.openLarge();
    auto* dialog = card.findChild<QDialog*>();
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    auto* large = dialog->findChild<ui::FigureCard*>();
    QVERIFY(large);
    QTRY_VERIFY(large->plot()->width() > 1000);
    QCOMPARE(large->actions().size(), 1);  // saving only
    const QStringList found = ui::figureLayoutProblems(*large->plot());
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    dialog->close();
  }
};

QTEST_MAIN(FiguresFitTest)
#include "test_figures_fit.moc"
