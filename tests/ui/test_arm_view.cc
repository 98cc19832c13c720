#include <sys/resource.h>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QtTest>
#include <optional>

#include "ui/arm_view/arm_view.h"

using namespace acrl;

namespace {

// Pixels close to the learner's forearm colour (lighting shades them, so by hue and strength).
int learnerPixels(const QImage& image) {
  int n = 0;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const QColor c = QColor::fromRgb(rgb.pixel(x, y));
      n += c.red() > 150 && c.green() > 50 && c.green() < c.red() * 0.8 && c.blue() < 80;
    }
  return n;
}

// This process's threads: name (comm) and nice value.
std::vector<std::pair<QString, int>> threads() {
  std::vector<std::pair<QString, int>> out;
  for (const QString& tid : QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    QFile comm("/proc/self/task/" + tid + "/comm");
    if (!comm.open(QIODevice::ReadOnly)) continue;
    errno = 0;
    const int nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid.toInt()));
    if (errno == 0) out.emplace_back(QString::fromLatin1(comm.readAll()).trimmed(), nice);
  }
  return out;
}

// An arm view of the given size on screen, and a spy on the frames it shows from then on.
struct ShownView {
  ShownView(int width, int height) : view(ArmModel::nao()) {
    view.resize(width, height);
    view.show();
    shown.emplace(&view, &ui::ArmView::frameShown);
  }
  // sets `scene`; false unless a frame is shown within 5 s
  bool showScene(const ArmScene& scene) {
    view.setScene(scene);
    return shown->wait(5000);
  }

  ui::ArmView view;
  std::optional<QSignalSpy> shown;
};

}  // namespace

class ArmViewTest : public QObject {
  Q_OBJECT

 private slots:
  void showsAFrameOfTheArms() {
    ShownView v(320, 240);
    QVERIFY(v.showScene({0.6, 1.0, 1.0, 0.05, std::nullopt, std::nullopt}));
    const QImage frame = v.view.lastFrame();
    QCOMPARE(frame.size(), QSize(320, 240) * v.view.devicePixelRatioF());
    QVERIFY(learnerPixels(frame) > 200);
    // the widget paints it: a grab is not one flat colour
    const QImage grabbed = v.view.grab().toImage();
    QVERIFY(learnerPixels(grabbed) > 200);
  }

  void followsTheWidgetSize() {
    ShownView v(200, 150);
    QVERIFY(v.showScene({0.3, 0.3, 0.3, 0.05, std::nullopt, std::nullopt}));
    v.view.resize(400, 300);
    QTRY_COMPARE_WITH_TIMEOUT(v.view.lastFrame().size(),
                              QSize(400, 300) * v.view.devicePixelRatioF(), 5000);
  }

  void rendersAtMostThirtyFramesASecond() {
    ShownView v(160, 120);
    QElapsedTimer clock;
    clock.start();
    // change the scene far faster than 30 Hz for one second
    while (clock.elapsed() < 1000) {
      v.view.setScene(
          {0.3 + 0.001 * (clock.elapsed() % 1000), 0.5, 0.5, 0.05, std::nullopt, std::nullopt});
      QTest::qWait(2);
    }
    QVERIFY(v.shown->count() >= 5);
    QVERIFY(v.shown->count() <= 32);  // one frame per 33 ms timer tick at most
  }

  void rendererYieldsToTheStepThread() {
    // one llvmpipe rasteriser thread instead of one per core, and the renderer's threads at
    // nice 10, so that neither competes with the session's step thread as an equal
    const bool presetByUser =
        qEnvironmentVariableIsSet("LP_NUM_THREADS") && qgetenv("LP_NUM_THREADS") != "1";
    ShownView v(160, 120);
    QVERIFY(v.showScene({0.3, 0.5, 0.5, 0.05, std::nullopt, std::nullopt}));
    if (presetByUser) QSKIP("LP_NUM_THREADS was set before the test");
    QCOMPARE(qgetenv("LP_NUM_THREADS"), QByteArray("1"));
    int rasterisers = 0, renderThreads = 0;
    for (const auto& [name, nice] : threads()) {
      if (!name.startsWith("llvmpipe") && name != "arm view") continue;
      rasterisers += name.startsWith("llvmpipe");
      ++renderThreads;
      QVERIFY2(nice == 10, qPrintable(QString("%1 at nice %2").arg(name).arg(nice)));
    }
    QCOMPARE(rasterisers, 1);
    QVERIFY(renderThreads >= 2);
  }

  void aStillSceneIsNotRedrawn() {
    ShownView v(160, 120);
    QVERIFY(v.showScene({0.3, 0.5, 0.5, 0.05, std::nullopt, std::nullopt}));
    QTest::qWait(300);
    QCOMPARE(v.shown->count(), 1);
  }
};

QTEST_MAIN(ArmViewTest)
#include "test_arm_view.moc"
