// The studio's look, protected by image baselines (tests/baselines/*.png): a handful of fixed scenes of
// the bundled demo and model, each compared with its committed picture within a per-pixel tolerance.
// After an intended change of the look: HV_UPDATE_BASELINES=1 hv_app_look_test, then look at every
// rewritten PNG before committing it.
#include "ImageBaseline.h"
#include "MainWindow.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/ViewInspector.h"

#include <QApplication>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <memory>
#include <vector>

class StudioLookTest : public QObject {
  Q_OBJECT

  hv::test::ImageBaseline baseline_{HV_BASELINE_DIR, HV_LOOK_OUTPUT_DIR};

  // A fresh copy of the demo for every window: the studio keeps an analysis cache beside a recording, and
  // frames analysed by an earlier test (or a user) would show on the timeline.
  QString freshDemo() {
    copies_.push_back(std::make_unique<QTemporaryDir>());
    const QString target = copies_.back()->filePath("demo");
    QDir().mkpath(target + "/depth");
    QDirIterator files(HV_DEMO_DIR, QDir::Files, QDirIterator::Subdirectories);
    while (files.hasNext()) {
      const QString source = files.next();
      const QString relative = QDir(HV_DEMO_DIR).relativeFilePath(source);
      QDir().mkpath(QFileInfo(target + "/" + relative).path());
      QFile::copy(source, target + "/" + relative);
    }
    return target;
  }
  std::vector<std::unique_ptr<QTemporaryDir>> copies_;

  // The demo's first frame, analysed by the bundled model, in a window of the studio's default size.
  void openDemo(hv::studio::MainWindow& window, int frame = 0) {
    window.setBatchMode(true);
    window.sceneView()->setCameraAnimationMs(0);  // the picture is of where a move ends
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(freshDemo()));
    hv::widgets::StudioDocument* document = window.document();
    if (frame > 0) document->goToFrame(frame);
    QTRY_VERIFY_WITH_TIMEOUT(document->currentAnalysis() != nullptr, 120000);
    settle();
  }
  // Layouts, repaints and the scene's camera moves finish before the picture is taken.
  static void settle() { QTest::qWait(1200); }

  // The window without its status bar, whose timings change from run to run.
  static QImage picture(hv::studio::MainWindow& window) {
    QImage image = window.grab().toImage();
    const QRect bar = window.statusBar()->geometry();
    QPainter painter(&image);
    painter.fillRect(QRect(bar.left() * image.width() / window.width(), bar.top() * image.height() / window.height(),
                           image.width(), image.height()),
                     Qt::black);
    return image;
  }

  void expectLook(const QString& name, hv::studio::MainWindow& window, double allowedShare = 0.01) {
    check(name, picture(window), allowedShare);
  }
  void expectLook(const QString& name, QWidget& widget, double allowedShare = 0.01) {
    check(name, widget.grab().toImage(), allowedShare);
  }
  void check(const QString& name, const QImage& image, double allowedShare) {
    const hv::test::BaselineComparison comparison = baseline_.check(name, image, allowedShare);
    qInfo("%s", qPrintable(comparison.message));
    QVERIFY2(comparison.matches, qPrintable(comparison.message));
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // the user's saved layout and recent files stay out of it
    QApplication::setOrganizationName("HandViewTests");
  }

  // The comparison itself: the same picture passes, a moved camera or a clipped label does not.
  void comparisonCatchesAChangedPicture() {
    QImage reference(400, 250, QImage::Format_RGB32);
    reference.fill(QColor(30, 32, 36));
    QPainter(&reference).fillRect(QRect(60, 40, 120, 90), QColor(250, 200, 40));
    const QString dir = QString(HV_LOOK_OUTPUT_DIR) + "/self";
    hv::test::ImageBaseline own(dir, dir);
    QVERIFY(QDir().mkpath(dir));
    QVERIFY(hv::test::ImageBaseline::normalised(reference).save(dir + "/square.png"));
    if (hv::test::ImageBaseline::updating()) return;  // check() writes instead of comparing then

    QVERIFY(own.check("square", reference).matches);
    QImage shifted = reference;
    shifted.fill(QColor(30, 32, 36));
    QPainter(&shifted).fillRect(QRect(61, 40, 120, 90), QColor(250, 200, 40));
    QVERIFY2(own.check("square", shifted).matches, "a one-pixel shift is forgiven");
    QImage moved = reference;
    moved.fill(QColor(30, 32, 36));
    QPainter(&moved).fillRect(QRect(100, 80, 120, 90), QColor(250, 200, 40));
    QVERIFY(!own.check("square", moved).matches);
    QImage dimmed = reference;
    QPainter(&dimmed).fillRect(QRect(60, 40, 120, 90), QColor(200, 150, 20));
    QVERIFY(!own.check("square", dimmed).matches);
  }

  void defaultView() {
    hv::studio::MainWindow window;
    openDemo(window);
    expectLook("default-view", window);
  }

  void sideView() {
    hv::studio::MainWindow window;
    openDemo(window);
    window.sceneView()->showViewpoint(hv::widgets::SceneView::Viewpoint::Side);
    settle();
    expectLook("side-view", window);
  }

  // A view opened large from the gallery (a double-click), with its skeleton and the ground truth.
  void galleryFocus() {
    hv::studio::MainWindow window;
    openDemo(window);
    auto* gallery = window.findChild<hv::widgets::ViewGallery*>();
    QVERIFY(gallery);
    gallery->openInspector(17);
    QTRY_VERIFY(gallery->inspector() && gallery->inspector()->isVisible());
    gallery->inspector()->resize(640, 680);
    settle();
    expectLook("gallery-focus-view", *gallery->inspector());
  }

  void compareMode() {
    hv::studio::MainWindow window;
    openDemo(window);
    window.document()->setCompareMode(true);
    settle();
    expectLook("compare-mode", window);
  }

  void teachingStages_data() {
    QTest::addColumn<int>("stage");
    QTest::newRow("virtual-cameras") << 3;
    QTest::newRow("confidences") << 6;
    QTest::newRow("fused-pose") << 8;
  }
  void teachingStages() {
    QFETCH(int, stage);
    hv::studio::MainWindow window;
    openDemo(window);
    window.showTeachingMode(stage);
    settle();
    expectLook(QString("teaching-%1").arg(QTest::currentDataTag()), window);
  }
};

QTEST_MAIN(StudioLookTest)
#include "StudioLookTest.moc"
