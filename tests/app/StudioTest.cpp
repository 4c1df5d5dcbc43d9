// The studio as users start it: its window, the --screenshot mode, and a process free of Qt 5.
#include "../core/TestData.h"
#include "MainWindow.h"
#include "StudioTranslator.h"
#include "hv/core/Log.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/io/AnnotationSet.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/UvdResultFile.h"
#include "hv/io/VideoFile.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/MetricsWidget.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/SkeletonStyle.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/VtkViewWidget.h"
#include "reactions/ExportResultsReaction.h"
#include "reactions/ExportVideoReaction.h"
#include "reactions/ImportComparisonReaction.h"
#include "reactions/SaveAnnotationsReaction.h"

#include <vtkAxis.h>
#include <vtkCamera.h>
#include <vtkChartXY.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProcess>
#include <QProcessEnvironment>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

class StudioTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  QString blobImage() {
    const QString path = dir_.filePath("blob.png");
    if (!QFile::exists(path)) {
      hv::test::BlobScene scene;
      scene.wall = true;
      hv::DepthImageFile::write(path.toStdString(),
                                hv::test::renderBlobScene(scene, hv::CameraIntrinsics::preset(hv::Dataset::Nyu)));
    }
    return path;
  }

  // The studio child keeps its settings (recent files, geometry) in the test's folder, not the user's.
  QProcessEnvironment isolatedEnvironment() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    return env;
  }

  static int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4) {
      for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    }
    return colours.size();
  }

  static hv::widgets::ViewGallery* gallery(hv::studio::MainWindow& window) {
    return window.findChild<hv::widgets::ViewGallery*>();
  }
  static hv::widgets::TimelineWidget* timeline(hv::studio::MainWindow& window) {
    return window.findChild<hv::widgets::TimelineWidget*>();
  }
  static QImage sceneImage(hv::studio::MainWindow& window) { return window.sceneView()->grabImage(); }
  // A reaction's work that ends in finished(bool): started by `start`, waited for with the event loop turning.
  template <typename Reaction, typename Start>
  static bool finishes(Reaction* reaction, Start start) {
    QSignalSpy done(reaction, &Reaction::finished);
    start();
    if (done.isEmpty() && !done.wait(180000)) return false;
    return done.first().first().toBool();
  }
  static bool exportResults(hv::studio::MainWindow& window, const QString& path) {
    auto* reaction = window.findChild<hv::studio::ExportResultsReaction*>("exportFrameResults");
    return finishes(reaction, [&] { reaction->exportTo(path); });
  }
  static bool importComparison(hv::studio::MainWindow& window, const QString& path) {
    auto* reaction = window.findChild<hv::studio::ImportComparisonReaction*>();
    return finishes(reaction, [&] { reaction->import({path}); });
  }
  static bool exportVideo(hv::studio::MainWindow& window, const QString& path, int first, int last) {
    auto* reaction = window.findChild<hv::studio::ExportVideoReaction*>();
    return finishes(reaction, [&] { reaction->exportTo(path, first, last); });
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");  // keep the user's settings out of it
    QVERIFY(dir_.isValid());
  }

  void windowHasTheMenusAndOpensADepthImage() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList menus;
    for (QAction* a : window.menuBar()->actions()) menus << a->text().remove('&');
    QCOMPARE(menus, (QStringList{"File", "Edit", "View", "Analysis", "Help"}));

    QVERIFY(!window.openRecording(dir_.filePath("missing.png")));  // a clear error, nothing opened
    QVERIFY(!window.document()->isOpen());
    QVERIFY(window.openRecording(blobImage()));
    // The hand is found and analysed as `handview analyze` would: the crop's cube and the rig appear with it.
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    const QImage scene = sceneImage(window);
    // The blob's points are coloured by depth: many colours besides the background.
    QVERIFY2(distinctColours(scene) > 5, "the scene shows no point cloud");
    QVERIFY(window.windowTitle().contains("blob.png"));
  }

  void stepsThroughTheDemoRecording() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(QString(HV_SOURCE_DIR) + "/resources/demo"));
    QCOMPARE(window.document()->frameCount(), 150);
    QVERIFY(window.document()->frame().groundTruthXyzMm.has_value());
    const QImage first = sceneImage(window);
    // The View menu's actions by their shortcuts (Xvfb has no window manager to make the window active,
    // which keyboard shortcuts need).
    auto action = [&](Qt::Key key) {
      for (QAction* a : window.findChildren<QAction*>()) {
        if (a->shortcut() == QKeySequence(key)) return a;
      }
      return static_cast<QAction*>(nullptr);
    };
    QVERIFY(action(Qt::Key_PageDown) && action(Qt::Key_PageUp));
    action(Qt::Key_PageDown)->trigger();
    action(Qt::Key_PageDown)->trigger();
    QCOMPARE(window.document()->frameIndex(), 2);
    action(Qt::Key_PageUp)->trigger();
    QCOMPARE(window.document()->frameIndex(), 1);
    QVERIFY(sceneImage(window) != first);  // the hand moved
  }

  // The networks run off the GUI thread; changing N or the selector then re-selects from the cached
  // analysis at once, and the gallery's gold "selected" frames follow.
  void analysesTheFrameAndReselectsFromTheCache() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(QString(HV_SOURCE_DIR) + "/resources/demo"));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->analysis(0) != nullptr, 120000);
    auto* views = window.findChild<QSpinBox*>("views");
    auto* selector = window.findChild<QComboBox*>("selector");
    auto* result = window.findChild<QLabel*>("selectionResult");
    QVERIFY(views && selector && result);
    selector->setCurrentIndex(selector->findData("teacher"));
    views->setValue(3);
    QVERIFY2(result->text().contains("TEACHER-3"), qPrintable(result->text()));
    QVERIFY(result->text().contains("fused error"));  // the demo has ground truth
    QVERIFY2(result->text().contains("rank correlation"), qPrintable(result->text()));
    auto gold = [&] {
      const QImage g = gallery(window)->grab().toImage();
      int n = 0;
      for (int y = 0; y < g.height(); ++y) {
        for (int x = 0; x < g.width(); ++x) n += g.pixel(x, y) == qRgb(255, 200, 40);
      }
      return n;
    };
    QVERIFY2(distinctColours(gallery(window)->grab().toImage()) > 20, "the gallery shows no views");
    const int three = gold();
    QVERIFY(three > 0);
    views->setValue(9);
    QVERIFY(!window.document()->analysing());  // nothing recomputed
    QVERIFY2(result->text().contains("TEACHER-9"), qPrintable(result->text()));
    QVERIFY2(gold() > 2 * three, "nine selected views should carry three times the gold frames of three");
    // At N = 25 most weights round to 0 %: their cameras' labels say "<1%", as no selected camera weighs nothing.
    views->setValue(25);
    auto* scene = window.findChild<hv::widgets::SceneView*>("sceneView");
    const std::optional<hv::Estimate> all = window.document()->currentEstimate();
    QVERIFY(scene && all && scene->labelledViews().size() == 25u);
    int small = 0;
    for (size_t k = 0; k < all->views.size(); ++k) {
      const QString label = scene->labelText(all->views[k]);
      QVERIFY2(label.startsWith(QString::number(all->views[k]) + " \u00b7 ") && !label.endsWith(" 0%"),
               qPrintable(label));
      if (all->weights[k] < 0.005) {
        QVERIFY2(label.endsWith("<1%"), qPrintable(label));
        ++small;
      }
    }
    QVERIFY2(small > 0, "no weight under 0.5 % at N = 25: nothing was shown");
    selector->setCurrentIndex(selector->findData("uniform"));
    views->setValue(4);  // UNIFORM has no 4-view subset: the panel snaps to 3
    QCOMPARE(views->value(), 3);
    QVERIFY2(result->text().contains("UNIFORM-3"), qPrintable(result->text()));
    QVERIFY(window.findChild<QLabel*>("modelLabel")->text().contains("Model"));
    // The skeletons draw over the cloud (an overlay layer) and each can be hidden from View > Skeletons.
    auto* showFused = window.findChild<QAction*>("show_fused");
    auto* showTruth = window.findChild<QAction*>("show_truth");
    QVERIFY(showFused && showTruth && showFused->isChecked());
    const QImage both = sceneImage(window);
    showFused->setChecked(false);
    showTruth->setChecked(false);
    const QImage neither = sceneImage(window);
    int differing = 0;
    for (int y = 0; y < both.height(); ++y) {
      for (int x = 0; x < both.width(); ++x) differing += both.pixel(x, y) != neither.pixel(x, y);
    }
    QVERIFY2(differing > 200, qPrintable(QString("hiding the skeletons changed only %1 pixels").arg(differing)));
    showFused->setChecked(true);
    showTruth->setChecked(true);
    QCOMPARE(sceneImage(window), both);
  }

  // The studio's export and `handview analyze` run the same loop: the same fused joints for the same options.
  // One definition (issue 26): a frame exported from the studio's own analysis, from its cache after a
  // restart, and from handview analyze's results opened in it (--results FILE, JSON and .h5) has
  // handview analyze's numbers: the opened ones exactly, the studio's own to a micrometre (below).
  void exportMatchesTheCommandLine() {
    const QString model = dir_.filePath("model");
    hv::ModelBundleInfo info;
    info.name = "export-test";
    info.jointLayout = "handview21";
    info.backbone = "resnet18";
    hv::ModelBundle::createRandom(info, 3)->save(model.toStdString());
    // A copy of the demo's first frames, so that the cache this test writes and reads is its own.
    const QString recording = dir_.filePath("export-demo");
    const auto demo = hv::openRecording(QString(HV_SOURCE_DIR).toStdString() + "/resources/demo");
    hv::HandViewRecording::write(recording.toStdString(), "export demo", 2, [&](int i) { return demo->frame(i); });
    const QString cliJson = dir_.filePath("cli.json"), cliH5 = dir_.filePath("cli.h5");
    for (const QString& out : {cliJson, cliH5}) {
      QProcess cli;
      cli.start(HV_CLI_BINARY, {"analyze", recording, "--frames", "0:1", "--model", model, "--device", "cpu",
                                "--selector", "teacher", "--views", "3", "--full", "--quiet", "--out", out});
      QVERIFY(cli.waitForFinished(120000));
      QCOMPARE(cli.exitCode(), 0);
    }
    const hv::FrameResults cli = hv::FrameResults::readJson(cliJson.toStdString());
    QCOMPARE(cli.frames.size(), size_t(1));
    const hv::FrameResult& expected = cli.frames[0];
    // Frame 0 exported from a studio on `recording` (after `prepare`) under teacher, N = 3.
    auto exported = [&](const QString& name, auto prepare) -> std::optional<hv::FrameResult> {
      hv::studio::MainWindow window;
      window.setBatchMode(true);
      window.show();
      if (!QTest::qWaitForWindowExposed(&window) || !window.openModel(model) || !window.openRecording(recording))
        return std::nullopt;
      prepare(window);
      auto* selector = window.findChild<QComboBox*>("selector");
      selector->setCurrentIndex(selector->findData("teacher"));
      window.findChild<QSpinBox*>("views")->setValue(3);
      const QString out = dir_.filePath(name);
      if (!exportResults(window, out)) return std::nullopt;
      const hv::FrameResults r = hv::FrameResults::readJson(out.toStdString());
      if (r.frames.size() != 1) return std::nullopt;
      return r.frames[0];
    };
    auto exactly = [](const hv::FrameResult& a, const hv::FrameResult& b) {
      return a.views == b.views && a.weights == b.weights && a.xyzMm == b.xyzMm && a.errorMm == b.errorMm &&
             a.teacherLogits == b.teacherLogits && a.studentLogits == b.studentLogits && a.viewXyzMm == b.viewXyzMm;
    };
    auto largestDifference = [](const hv::FrameResult& a, const hv::FrameResult& b) {
      return (a.xyzMm - b.xyzMm).cwiseAbs().maxCoeff();
    };
    // The studio's own analysis; the studio leaves a core to its GUI, so LibTorch sums in another order
    // than the CLI: equal to a micrometre.
    // The frame analysed by the studio itself (not only by the export), so that it goes into the cache.
    bool analysed = false;
    const std::optional<hv::FrameResult> studio = exported("studio.json", [&](hv::studio::MainWindow& window) {
      analysed = QTest::qWaitFor([&] { return window.document()->store().has(0); }, 120000);
    });
    QVERIFY(analysed && studio);
    QCOMPARE(studio->views, expected.views);
    std::printf("studio export vs handview analyze: largest joint difference %.2g mm\n",
                largestDifference(*studio, expected));
    QVERIFY2(largestDifference(*studio, expected) < 1e-3,
             qPrintable(QString("joints differ by %1 mm").arg(largestDifference(*studio, expected))));
    // After a restart the frame comes from the cache, not from a network: the same numbers bit for bit.
    bool fromCache = false;
    const std::optional<hv::FrameResult> cached = exported("cached.json", [&](hv::studio::MainWindow& window) {
      fromCache = window.document()->store().has(0) && window.document()->analysisSource().contains("cache");
    });
    QVERIFY(cached);
    QVERIFY2(fromCache, "the restarted studio did not find the frame in its cache");
    QVERIFY(exactly(*cached, *studio));
    // handview analyze's own results opened in the studio: exactly its numbers.
    for (const QString& results : {cliJson, cliH5}) {
      const std::optional<hv::FrameResult> opened = exported("opened.json", [&](hv::studio::MainWindow& window) {
        window.document()->openResults(results);
        // Read, not run: the status bar says so rather than "analysis 0 ms".
        auto* device = window.findChild<QLabel*>("deviceStatus");
        QTRY_VERIFY(device->text().contains("read from file"));
      });
      QVERIFY(opened);
      QVERIFY2(
          exactly(*opened, expected),
          qPrintable(QString("%1: joints differ by %2 mm").arg(results).arg(largestDifference(*opened, expected))));
    }
  }

  // Analyse All fills the timeline's error strip and the metrics; Next Worst goes to the largest error;
  // the strip follows a change of N without analysing again.
  void timelineShowsEveryFramesErrorAndFindsTheWorst() {
    const QString model = dir_.filePath("tiny-model");
    hv::ModelBundleInfo info;
    info.name = "tiny";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    hv::ModelBundle::createRandom(info, 4)->save(model.toStdString());
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openModel(model));
    QVERIFY(window.openRecording("synth:1000003:12"));  // the procedural hand, generated on demand
    auto* selector = window.findChild<QComboBox*>("selector");
    selector->setCurrentIndex(selector->findData("teacher"));
    window.findChild<QSpinBox*>("views")->setValue(3);
    // The window updates its timeline on the sweep's finished signal, connected before this spy.
    QSignalSpy finished(window.document()->sweep(), &hv::widgets::RecordingSweep::finished);
    window.findChild<QPushButton*>("analyseAll")->click();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
    QCOMPARE(window.document()->sweep()->done(), 12);
    hv::SelectionOptions three;
    three.selector = hv::Selector::Teacher;
    three.views = 3;
    const std::vector<double> errors = window.document()->sweep()->frameErrors(three);
    QCOMPARE(errors.size(), size_t(12));
    for (double e : errors) QVERIFY(std::isfinite(e) && e > 0);
    const int worst = int(std::max_element(errors.begin(), errors.end()) - errors.begin());
    window.document()->goToFrame(worst == 0 ? 1 : 0);
    window.findChild<QPushButton*>("nextWorst")->click();
    QCOMPARE(window.document()->frameIndex(), worst);
    std::vector<double> sorted = errors;
    std::sort(sorted.rbegin(), sorted.rend());
    window.findChild<QPushButton*>("nextWorst")->click();  // then the second worst
    QCOMPARE(errors[size_t(window.document()->frameIndex())], sorted[1]);
    QVERIFY2(distinctColours(timeline(window)->grab().toImage()) > 5, "the error strip is not coloured");
    QVERIFY2(distinctColours(window.findChild<QWidget*>("metrics")->grab().toImage()) > 5, "no metrics drawn");
    window.findChild<QSpinBox*>("views")->setValue(9);
    three.views = 9;
    QVERIFY(window.document()->sweep()->frameErrors(three) != errors);
    QVERIFY(!window.document()->sweep()->running());
  }

  // A small recording of the procedural hand, with a tiny model: the annotation tests need analyses, not accuracy.
  QString annotationRecording(const QString& name) {
    const QString path = dir_.filePath(name);
    const auto source = hv::openRecording("synth:7:3");
    hv::HandViewRecording::write(path.toStdString(), "annotation test", 3, [&](int i) { return source->frame(i); });
    return path;
  }
  QString tinyModel() {
    const QString model = dir_.filePath("tiny-model");
    if (!QFile::exists(model + "/model.json")) {
      hv::ModelBundleInfo info;
      info.name = "tiny";
      info.jointLayout = "handview21";
      info.backbone = "resnet18-tiny";
      hv::ModelBundle::createRandom(info, 4)->save(model.toStdString());
    }
    return model;
  }
  // A shown studio of `size` with the tiny model and `recording` open (the first analysis may still run).
  bool openOnTinyModel(hv::studio::MainWindow& window, const QString& recording, QSize size) {
    window.setBatchMode(true);
    window.resize(size);
    window.show();
    return QTest::qWaitForWindowExposed(&window) && window.openModel(tinyModel()) && window.openRecording(recording);
  }
  static QAction* actionWithShortcut(QWidget& window, const QKeySequence& key) {
    for (QAction* a : window.findChildren<QAction*>()) {
      if (a->shortcuts().contains(key)) return a;
    }
    return nullptr;
  }
  // Drags corrected joint `joint` in gallery view `view` by (dx, dy) widget pixels with the mouse.
  static void dragJoint(hv::studio::MainWindow& window, int view, int joint, int dx, int dy) {
    hv::widgets::ViewGallery* views = gallery(window);
    const QPoint from = views->widgetPosition(view, *views->annotationJointInView(view, joint)).toPoint();
    const QPoint to = from + QPoint(dx, dy);
    QTest::mousePress(views, Qt::LeftButton, {}, from);
    QTest::mouseMove(views, from + QPoint(dx / 2, dy / 2));
    QTest::mouseMove(views, to);
    QTest::mouseRelease(views, Qt::LeftButton, {}, to);
  }

  // Tag, note, flag, three dragged joints, one undone, saved, reopened: the same state; then an unsaved
  // edit survives a "crash" through the autosave, and a sidecar changed on disk is not overwritten.
  void annotatesUndoesSavesAndReopens() {
    const QString recording = annotationRecording("annotated");
    const QString sidecar = QString::fromStdString(hv::AnnotationSet::sidecarPath(recording.toStdString()));
    std::string saved;
    {
      hv::studio::MainWindow window;
      QVERIFY(openOnTinyModel(window, recording, {1500, 1000}));
      QTRY_VERIFY_WITH_TIMEOUT(window.document()->analysis(0) != nullptr, 120000);
      QTRY_VERIFY(gallery(window)->geometry().has_value());
      QCOMPARE(window.document()->annotations()->path(), sidecar);

      auto* tags = window.findChild<QListWidget*>("annotationTags");
      QVERIFY(tags && tags->count() >= 6);
      tags->setCurrentRow(0);  // "occlusion"
      QTest::keyClick(tags, Qt::Key_Space);
      QCOMPARE(window.document()->annotations()->frame(0).tags, std::set<std::string>{"occlusion"});
      auto* note = window.findChild<QPlainTextEdit*>("annotationNote");
      QTest::keyClicks(note, "thumb hidden");
      QCOMPARE(window.document()->annotations()->frame(0).note, std::string("thumb hidden"));
      auto* flag = window.findChild<QCheckBox*>("annotationFlag");
      QTest::mouseClick(flag, Qt::LeftButton, {}, QPoint(8, flag->height() / 2));
      QVERIFY(window.document()->annotations()->frame(0).flagged);
      window.findChild<QPushButton*>("startFromTruth")->click();
      const Eigen::MatrixX3d truth = *window.document()->frame().groundTruthXyzMm;
      QVERIFY(window.document()->annotations()->frame(0).jointsXyzMm == truth);
      QCOMPARE(window.document()->annotations()->undoStack()->count(), 4);  // the typed note is one step

      // Three joints dragged in three views: each lands under the mouse in its view, keeping its depth there.
      const hv::ViewGeometry geometry = *gallery(window)->geometry();
      const std::array<std::array<int, 4>, 3> drags = {{{12, 8, 9, -6}, {6, 12, -7, 5}, {18, 16, 6, 8}}};
      for (const auto& [view, joint, dx, dy] : drags) {
        const Eigen::Vector3d before = geometry.originalXyzToCrop(
            view, window.document()->annotations()->frame(0).jointsXyzMm->row(joint).transpose());
        const QPointF target = gallery(window)->widgetPosition(view, before.head<2>()).toPoint() + QPoint(dx, dy);
        dragJoint(window, view, joint, dx, dy);
        const Eigen::Vector3d after = geometry.originalXyzToCrop(
            view, window.document()->annotations()->frame(0).jointsXyzMm->row(joint).transpose());
        const Eigen::Vector2d expected = gallery(window)->cropPosition(target)->second;
        QVERIFY2((after.head<2>() - expected).norm() < 1e-6,
                 qPrintable(QString("joint %1 is not under the mouse").arg(joint)));
        QVERIFY(std::abs(after.z() - before.z()) < 1e-9);
        QVERIFY((window.document()->annotations()->frame(0).jointsXyzMm->row(joint) - truth.row(joint)).norm() > 1);
      }
      QCOMPARE(window.document()->annotations()->undoStack()->count(), 7);  // one step per drag
      QVERIFY(window.isWindowModified());
      QAction* undo = actionWithShortcut(window, QKeySequence(QKeySequence::Undo));
      QVERIFY(undo && actionWithShortcut(window, QKeySequence("Ctrl+Shift+Z")));
      undo->trigger();  // the third drag
      QVERIFY(window.document()->annotations()->frame(0).jointsXyzMm->row(16) == truth.row(16));
      QVERIFY(window.document()->annotations()->frame(0).jointsXyzMm->row(12) != truth.row(12));
      {
        const QImage shown = gallery(window)->grab().toImage();
        const QPoint at = gallery(window)->widgetPosition(12, *gallery(window)->annotationJointInView(12, 8)).toPoint();
        const QColor corrected = hv::widgets::skeletonStyle(hv::widgets::SkeletonRole::Corrected).colour();
        int magenta = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) magenta += shown.pixelColor(at + QPoint(dx, dy)) == corrected;
        }
        QVERIFY2(magenta > 0, "the corrected joint is not drawn where it is");
      }
      QAction* save = actionWithShortcut(window, QKeySequence(QKeySequence::Save));
      QVERIFY(save);
      save->trigger();
      QVERIFY(QFile::exists(sidecar));
      QVERIFY(!window.document()->annotations()->isModified());
      saved = window.document()->annotations()->set().toJson();
      QCOMPARE(hv::AnnotationSet::read(sidecar.toStdString()).toJson(), saved);
    }
    std::string edited;
    {
      hv::studio::MainWindow window;
      window.setBatchMode(true);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(window.openModel(tinyModel()));
      QVERIFY(window.openRecording(recording));
      QCOMPARE(window.document()->annotations()->set().toJson(), saved);  // reopened: identical
      QCOMPARE(window.findChild<QPlainTextEdit*>("annotationNote")->toPlainText(), QString("thumb hidden"));
      QVERIFY(window.findChild<QCheckBox*>("annotationFlag")->isChecked());
      QCOMPARE(window.findChild<QListWidget*>("annotationTags")->item(0)->checkState(), Qt::Checked);
      // The timeline's filter marks the tagged frame and Next Match goes there.
      auto* filter = window.findChild<QComboBox*>("frameFilter");
      filter->setCurrentIndex(filter->findData("tag:occlusion"));
      QCOMPARE(timeline(window)->nextMarked(2), 0);
      window.document()->goToFrame(2);
      window.findChild<QPushButton*>("nextMatch")->click();
      QCOMPARE(window.document()->frameIndex(), 0);
      // An unsaved edit, then the window goes away without closing (a crash): the autosave keeps it.
      QTest::mouseClick(window.findChild<QCheckBox*>("annotationFlag"), Qt::LeftButton, {}, QPoint(8, 8));
      QVERIFY(!window.document()->annotations()->frame(0).flagged);
      edited = window.document()->annotations()->set().toJson();
      QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(window.document()->annotations()->autosavePath()), 10000);
      window.hide();
    }
    {
      hv::studio::MainWindow window;
      window.setBatchMode(true);  // batch mode recovers without asking
      QVERIFY(window.openModel(tinyModel()));
      QVERIFY(window.openRecording(recording));
      QCOMPARE(window.document()->annotations()->set().toJson(), edited);
      QVERIFY(window.document()->annotations()->isModified());  // recovered, not yet saved
      QCOMPARE(hv::AnnotationSet::read(sidecar.toStdString()).toJson(), saved);
      // Someone else rewrites the sidecar: saving refuses to overwrite it, and nothing is lost.
      hv::AnnotationSet theirs = hv::AnnotationSet::read(sidecar.toStdString());
      hv::FrameAnnotation note;
      note.note = "written by someone else";
      theirs.setFrame(2, note);
      theirs.write(sidecar.toStdString());
      QVERIFY(!window.findChild<hv::studio::SaveAnnotationsReaction*>()->save());
      QCOMPARE(hv::AnnotationSet::read(sidecar.toStdString()).toJson(), theirs.toJson());
      QVERIFY(window.document()->annotations()->isModified());
      window.document()->annotations()->undoStack()->undo();  // undoing the recovery gives the saved state back
      QCOMPARE(window.document()->annotations()->set().toJson(), saved);
    }
  }

  // Placing a joint by clicking it in two views puts it where the two rays meet.
  void placesAJointFromTwoViews() {
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, annotationRecording("placed"), {1500, 1000}));
    QTRY_VERIFY_WITH_TIMEOUT(gallery(window)->geometry().has_value(), 120000);
    window.findChild<QPushButton*>("startFromTruth")->click();
    const Eigen::Vector3d target =
        window.document()->frame().groundTruthXyzMm->row(8).transpose() + Eigen::Vector3d(6, -5, 8);
    const hv::ViewGeometry geometry = *gallery(window)->geometry();
    window.findChild<hv::widgets::AnnotationPanel*>()->selectJoint(8);
    window.findChild<QPushButton*>("placeInTwoViews")->click();
    for (int view : {6, 18}) {
      const QPoint click =
          gallery(window)->widgetPosition(view, geometry.originalXyzToCrop(view, target).head<2>()).toPoint();
      QTest::mouseClick(gallery(window), Qt::LeftButton, {}, click);
    }
    const Eigen::Vector3d placed = window.document()->annotations()->frame(0).jointsXyzMm->row(8).transpose();
    // A click is one screen pixel: about two crop pixels here, so a few millimetres.
    const double pixelMm = 280.0 / gallery(window)->widgetPosition(0, {176, 0}).x();
    std::printf("joint placed from two clicks: %.2f mm from the target (screen pixel = %.2f mm)\n",
                (placed - target).norm(), pixelMm);
    QVERIFY((placed - target).norm() < 2 * pixelMm);
    // The two views clicked, by their numbers (once "views -1 and 18": the first was forgotten first).
    const QString status = window.findChild<QLabel*>("annotationStatus")->text();
    QVERIFY2(status.contains("Placed") && status.contains("views 6 and 18"), qPrintable(status));
    QVERIFY(window.document()->annotations()->undoStack()->undoText().contains("Views 6 and 18"));
    QVERIFY(!window.findChild<QPushButton*>("placeInTwoViews")->isChecked());
  }

  // A folder dropped on the window opens (a model bundle as the model); the scene can look through any camera.
  void dropsARecordingAndLooksThroughCameras() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto drop = [&](const QString& path) {
      QMimeData data;
      data.setUrls({QUrl::fromLocalFile(path)});
      QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(&window, &enter);
      QVERIFY(enter.isAccepted());
      QDropEvent dropped(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(&window, &dropped);
    };
    drop(tinyModel());
    QCOMPARE(window.document()->bundle().info().name, std::string("tiny"));
    drop(QString(HV_SOURCE_DIR) + "/resources/demo");
    QVERIFY(window.document()->isOpen());
    QCOMPARE(window.document()->frameCount(), 150);

    vtkCamera* camera = window.sceneView()->renderer()->GetActiveCamera();
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    const Eigen::Vector3d c = window.document()->currentAnalysis()->crop.centreXyzMm;
    window.sceneView()->setCameraAnimationMs(0);  // there at once, not after the short flight
    window.sceneView()->lookThroughOriginalCamera();
    QVERIFY(Eigen::Map<const Eigen::Vector3d>(camera->GetPosition()).norm() < 1e-6);
    window.sceneView()->lookThroughVirtualCamera(
        0);  // elevation and azimuth -60: on the sphere around the hand, tilted
    const Eigen::Vector3d position = Eigen::Map<const Eigen::Vector3d>(camera->GetPosition());
    QVERIFY(std::abs((position - c).norm() - c.norm()) < 1e-6);
    QVERIFY(position.norm() > 100);
    QVERIFY((Eigen::Map<const Eigen::Vector3d>(camera->GetFocalPoint()) - c).norm() < 1e-6);
    QVERIFY(!window.sceneView()->legendRect().isEmpty());  // drawn by VTK, so that exports keep it

    // A click on a camera in the scene picks that view in the gallery; hovering describes it.
    window.openModel(tinyModel());
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->analysis(0) != nullptr, 120000);
    // Where VTK draws each camera centre; the first on screen is clicked.
    vtkRenderer* renderer = window.sceneView()->renderer();
    const double ratio = window.sceneView()->devicePixelRatioF();
    int view = -1;
    QPoint at;
    for (int v = 0; v < 25 && view < 0; ++v) {
      const Eigen::Vector3d p = hv::VirtualCameraRig::grid25().rotation(v).transpose() * (-c) + c;
      renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
      renderer->WorldToDisplay();
      double display[3];
      renderer->GetDisplayPoint(display);
      at = QPoint(int(std::lround(display[0] / ratio)),
                  int(std::lround(window.sceneView()->height() - display[1] / ratio)));
      if (display[2] > 0 && display[2] < 1 && window.sceneView()->rect().adjusted(20, 20, -20, -20).contains(at))
        view = v;
    }
    QVERIFY2(view >= 0, "no camera on screen");
    QCOMPARE(window.sceneView()->cameraAt(at), view);
    QCOMPARE(window.sceneView()->cameraAt(at + QPoint(40, 40)) == view, false);
    QTest::mouseClick(window.sceneView(), Qt::LeftButton, {}, at);
    QCOMPARE(window.document()->pickedView(), view);
    const QString described = window.sceneView()->cameraDescription(view);
    QVERIFY2(described.contains(QString("View %1").arg(view)) && described.contains("confidence"),
             qPrintable(described));
  }

  // Other methods' UVD files join the metrics' success curve, scored against the recording's ground truth.
  void importsOtherMethodsResultsForComparison() {
    const QString recording = annotationRecording("compared");
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, recording, {1400, 900}));
    const hv::HandViewRecording source(recording.toStdString());
    std::vector<Eigen::MatrixX3d> perfect, shifted;
    for (int i = 0; i < source.frameCount(); ++i) {
      const Eigen::MatrixX3d truth = *source.frame(i).groundTruthXyzMm;
      Eigen::MatrixX3d a(truth.rows(), 3), b(truth.rows(), 3);
      for (Eigen::Index j = 0; j < truth.rows(); ++j) {
        a.row(j) = source.intrinsics().xyzToUvd(truth.row(j).transpose()).transpose();
        b.row(j) = source.intrinsics().xyzToUvd(truth.row(j).transpose() + Eigen::Vector3d(3, 4, 0)).transpose();
      }
      perfect.push_back(a);
      shifted.push_back(b);
    }
    hv::UvdResultFile::write(dir_.filePath("perfect.txt").toStdString(), perfect);
    hv::UvdResultFile::write(dir_.filePath("shifted.txt").toStdString(), shifted);
    hv::UvdResultFile::write(dir_.filePath("short.txt").toStdString(), {perfect[0]});
    QVERIFY(importComparison(window, dir_.filePath("perfect.txt")));
    QVERIFY(importComparison(window, dir_.filePath("shifted.txt")));
    QVERIFY(!importComparison(window, dir_.filePath("short.txt")));  // one line for three frames: refused
    const auto& comparisons = window.document()->comparisons();
    QCOMPARE(comparisons.size(), size_t(2));
    QCOMPARE(comparisons[0].name, std::string("perfect"));
    QVERIFY(comparisons[0].meanErrorMm < 0.01);                // UVD text keeps 3 decimals
    QVERIFY(std::abs(comparisons[1].meanErrorMm - 5) < 0.01);  // |(3, 4, 0)| = 5 mm
    const QImage metrics = window.findChild<hv::widgets::MetricsWidget*>()->grab().toImage();
    int coloured = 0;
    for (int y = 0; y < metrics.height(); ++y) {
      for (int x = 0; x < metrics.width(); ++x)
        coloured += metrics.pixelColor(x, y) == hv::widgets::MetricsWidget::comparisonColour(1);
    }
    QVERIFY2(coloured > 20, "the imported curve is not drawn");
  }

  // File > Export Video: one video frame per recording frame, each filmed with its analysis shown.
  void exportsPlaybackAsVideo() {
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, annotationRecording("filmed"), {1000, 700}));
    const QString out = dir_.filePath("playback.avi");
    QVERIFY(exportVideo(window, out, 0, 3));
    QCOMPARE(hv::VideoFile::frameCount(out.toStdString()), 3);
    QVERIFY(window.document()->analysis(2) != nullptr);  // the last frame was analysed before it was filmed
    QVERIFY(!QFile::exists(out + ".part.avi"));
    QVERIFY(!exportVideo(window, dir_.filePath("playback.gif"), 0, 1));  // an unknown format, said so
    QVERIFY(!QFile::exists(dir_.filePath("playback.gif")));
  }

  // After a video export the gallery still follows the frames: stepping shows the new frame's views.
  void galleryFollowsFramesAfterAVideoExport() {
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, annotationRecording("filmed-then-stepped"), {1000, 700}));
    window.setBatchMode(false);  // the progress dialog as a user has it
    QVERIFY(exportVideo(window, dir_.filePath("stepped.avi"), 0, 2));
    QCOMPARE(window.document()->frameIndex(), 1);
    const QImage filmed = gallery(window)->grab().toImage();
    window.document()->goToFrame(2);
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->analysis(2) != nullptr, 120000);
    QTRY_VERIFY(gallery(window)->geometry().has_value());
    const hv::FrameAnalysis& a = *window.document()->analysis(2);
    const hv::ViewGeometry expected(a.crop, a.intrinsics, hv::VirtualCameraRig::grid25());
    const Eigen::Vector3d centre = a.crop.centreXyzMm;
    QVERIFY((gallery(window)->geometry()->originalXyzToCrop(7, centre) - expected.originalXyzToCrop(7, centre)).norm() <
            1e-9);
    QVERIFY(gallery(window)->grab().toImage() != filmed);
  }

  // Teaching mode: every stage of the strip shows its product for the frame and says what it does.
  void teachingModeWalksThroughThePipeline() {
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, annotationRecording("taught"), {1400, 900}));
    QTRY_VERIFY_WITH_TIMEOUT(gallery(window)->geometry().has_value(), 120000);
    auto* dock = window.findChild<QDockWidget*>("pipelineDock");
    QVERIFY(dock && !dock->isVisible());
    QAction* teaching = actionWithShortcut(window, QKeySequence("Ctrl+T"));
    QVERIFY(teaching);
    teaching->trigger();
    QVERIFY(dock->isVisible());
    auto* text = window.findChild<QLabel*>("stageText");
    for (int stage = 0; stage < hv::widgets::PipelineStrip::StageCount; ++stage) {
      window.findChild<QToolButton*>(QString("stage%1").arg(stage))->click();
      QCOMPARE(window.findChild<hv::widgets::PipelineStrip*>()->stage(), stage);
      QVERIFY2(text->text().contains(hv::widgets::PipelineStrip::explanation(stage).left(30)),
               qPrintable(text->text()));
      QVERIFY2(!text->text().contains("not analysed"), qPrintable(text->text()));
      if (stage == hv::widgets::PipelineStrip::Depth || stage == hv::widgets::PipelineStrip::Crop ||
          stage == hv::widgets::PipelineStrip::Confidences) {
        QVERIFY2(distinctColours(window.findChild<hv::widgets::PipelineStrip*>()->picture()) > 3,
                 qPrintable(QString("stage %1 shows no picture").arg(stage)));
      }
    }
    QVERIFY(text->text().contains("joints from views"));
  }

  // Compare mode marks both top-N on the rig: the scene's pixels inside a camera have its marker colour.
  void compareModeMarksBothSelectionsOnTheRig() {
    hv::studio::MainWindow window;
    QVERIFY(openOnTinyModel(window, QString(HV_SOURCE_DIR) + "/resources/demo", {1400, 900}));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->analysis(0) != nullptr, 120000);
    window.findChild<QSpinBox*>("views")->setValue(9);
    window.findChild<QCheckBox*>("compareMode")->click();
    const hv::FrameAnalysis& a = *window.document()->analysis(0);
    hv::SelectionOptions teacher = window.document()->selectionOptions(), student = teacher;
    teacher.selector = hv::Selector::Teacher;
    student.selector = hv::Selector::Student;
    const std::vector<int> t = hv::select(a, teacher).views, s = hv::select(a, student).views;
    vtkRenderer* renderer = window.sceneView()->renderer();
    const Eigen::Vector3d c = a.crop.centreXyzMm;
    // The skeletons are drawn over the rig (and camera 12 is right in front of the hand from here): the
    // cameras alone.
    using Skeleton = hv::widgets::SceneView::Skeleton;
    for (Skeleton k : {Skeleton::Truth, Skeleton::Fused, Skeleton::Picked, Skeleton::Corrected, Skeleton::SecondRun})
      window.sceneView()->setSkeletonVisible(k, false);
    // From behind the original camera, on the line through the hand: no rig camera hides another (the
    // default overview looks across the cap, where neighbours overlap).
    const Eigen::Vector3d eye = -3 * c;
    renderer->GetActiveCamera()->SetPosition(eye.data());
    renderer->GetActiveCamera()->SetFocalPoint(c.data());
    renderer->GetActiveCamera()->SetViewUp(0, -1, 0);
    renderer->GetActiveCamera()->SetViewAngle(35);
    renderer->ResetCameraClippingRange();
    const QImage scene = sceneImage(window);
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    int checked = 0;
    for (int v = 0; v < 25; ++v) {
      const bool byT = std::count(t.begin(), t.end(), v) > 0, byS = std::count(s.begin(), s.end(), v) > 0;
      if (!byT && !byS) continue;
      const QColor expected = byT && byS ? QColor(255, 255, 255) : byT ? QColor(60, 220, 255) : QColor(255, 150, 40);
      // A point inside the camera's frustum, most of the way from its apex to its base.
      const Eigen::Vector3d inside =
          hv::CameraRigLayer::cameraCentre(rig, v, c) + 0.07 * c.norm() * 0.8 * rig.rotation(v).transpose().col(2);
      renderer->SetWorldPoint(inside.x(), inside.y(), inside.z(), 1.0);
      renderer->WorldToDisplay();
      double d[3];
      renderer->GetDisplayPoint(d);
      const QPoint at{static_cast<int>(d[0]), static_cast<int>(scene.height() - d[1])};
      if (!scene.rect().adjusted(3, 3, -3, -3).contains(at)) continue;
      int matching = 0;
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) matching += scene.pixelColor(at + QPoint(dx, dy)) == expected;
      }
      QVERIFY2(matching > 0, qPrintable(QString("camera %1 is not drawn in %2").arg(v).arg(expected.name())));
      ++checked;
    }
    QVERIFY(checked >= 3);
  }

  // While a frame is analysed the event loop keeps turning: a 10 ms timer's largest gap is the latency.
  void guiStaysResponsiveDuringAnalysis() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QElapsedTimer clock;
    qint64 last = 0, worst = 0;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      worst = std::max(worst, now - last);
      last = now;
    });
    // A copy of a demo frame: the demo itself may have an analysis cache beside it, and a cached frame is
    // not analysed at all.
    const QString path = dir_.filePath("responsive");
    const auto demo = hv::openRecording(QString(HV_SOURCE_DIR).toStdString() + "/resources/demo");
    hv::HandViewRecording::write(path.toStdString(), "responsiveness", 1, [&](int) { return demo->frame(0); });
    QVERIFY(window.openRecording(path));
    QVERIFY(window.document()->analysing());  // the analysis runs on a worker thread
    clock.start();
    tick.start(10);
    QTRY_VERIFY_WITH_TIMEOUT(!window.document()->analysing(), 120000);
    tick.stop();
    std::printf("event-loop latency during one analysis: max %lld ms\n", static_cast<long long>(worst));
    QVERIFY2(worst < 500, qPrintable(QString("the GUI thread stalled for %1 ms").arg(worst)));
  }

  // What the libraries report through hv::Log shows in the status bar, also when it comes from a worker
  // thread; once the window is gone nothing is left pointing at it.
  void libraryMessagesReachTheStatusBar() {
    {
      hv::studio::MainWindow window;
      window.show();
      std::thread([] { hv::Log::warning("a batch overflowed in fp16"); }).join();
      QTRY_COMPARE(window.statusBar()->currentMessage(), QString("a batch overflowed in fp16"));
    }
    hv::Log::warning("after the window");  // the sink the window installed is gone with it
    QCoreApplication::processEvents();
  }

  void screenshotModeWritesANonBlankPng() {
    const QString out = dir_.filePath("shot.png");
    QProcess studio;
    studio.setProcessEnvironment(isolatedEnvironment());
    studio.start(HV_STUDIO_BINARY, {"--screenshot", out, "--size", "1000x700", blobImage()});
    QVERIFY(studio.waitForFinished(60000));
    QCOMPARE(studio.exitCode(), 0);
    const QImage image(out);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1000, 700));
    QVERIFY2(distinctColours(image) > 20, "the screenshot is blank");

    QProcess sharp;  // --scale: the same window at twice the resolution
    sharp.setProcessEnvironment(isolatedEnvironment());
    sharp.start(HV_STUDIO_BINARY,
                {"--screenshot", dir_.filePath("shot2.png"), "--size", "1000x700", "--scale", "2", blobImage()});
    QVERIFY(sharp.waitForFinished(60000));
    QCOMPARE(sharp.exitCode(), 0);
    QCOMPARE(QImage(dir_.filePath("shot2.png")).size(), QSize(2000, 1400));

    QProcess broken;
    broken.setProcessEnvironment(isolatedEnvironment());
    broken.start(HV_STUDIO_BINARY, {"--screenshot", dir_.filePath("x.png"), dir_.filePath("nothing.png")});
    QVERIFY(broken.waitForFinished(60000));
    QCOMPARE(broken.exitCode(), 1);
    QVERIFY(broken.readAllStandardError().contains("nothing.png"));
  }

  // Every string a menu shows, sub-menus included, with the menu path for failure messages.
  static void collectMenuTexts(const QList<QAction*>& actions, const QString& path, QStringList& out) {
    for (QAction* action : actions) {
      if (action->isSeparator() || action->text().isEmpty()) continue;
      out << path + action->text();
      if (action->menu()) collectMenuTexts(action->menu()->actions(), path + action->text() + " > ", out);
    }
  }

  void speaksChineseWhereTheLocaleIsChinese() {
    QVERIFY(hv::studio::StudioTranslator::availableLanguages().contains("zh_CN"));
    auto& app = *qApp;
    struct BackToEnglish {  // also when a check fails, so that later tests see the source strings
      ~BackToEnglish() { hv::studio::StudioTranslator::uninstall(*qApp); }
    } guard;
    QSettings().remove("recentFiles");  // file names in File > Open Recent are not for translating
    QCOMPARE(hv::studio::StudioTranslator::install(app, QLocale("zh_CN")), QString("zh_CN"));
    {
      hv::studio::MainWindow window;
      window.setBatchMode(true);
      window.show();
      QStringList menus;
      for (QAction* a : window.menuBar()->actions()) menus << a->text();
      QCOMPARE(menus.size(), 5);  // the Analysis menu's title is translated by the integrator
      QCOMPARE(menus.first(), QString("文件(&F)"));
      QCOMPARE(menus.last(), QString("帮助(&H)"));
      // No English left anywhere in the menus, dock toggles included; only the English choice of
      // View > Language keeps its own name.
      QStringList texts;
      collectMenuTexts(window.menuBar()->actions(), {}, texts);
      const QRegularExpression han("[\\x{4e00}-\\x{9fff}]");
      for (const QString& text : texts) {
        if (text.endsWith("> English")) continue;
        QVERIFY2(text.contains(han), qPrintable("untranslated: " + text));
      }
      QVERIFY(texts.size() > 30);
      // The panels' buttons too, the teaching strip's stages included (names kept in a table need
      // marking for lupdate, which once missed them), and the annotation tools that teaching mode sets
      // aside.
      QSet<const QAbstractButton*> buttons;
      for (const bool teaching : {false, true}) {
        if (teaching) window.showTeachingMode(4);
        for (const QAbstractButton* b : window.findChildren<QAbstractButton*>()) {
          if (b->text().isEmpty() || !b->isVisible()) continue;
          QVERIFY2(b->text().contains(han), qPrintable("untranslated button: " + b->text()));
          buttons.insert(b);
        }
      }
      QVERIFY2(buttons.size() > 20, qPrintable(QString::number(buttons.size())));
      // Joints by their Chinese names: in the gallery's hover, the per-joint chart and the correction table.
      QVERIFY(window.openRecording("synth:1000003:1"));
      QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
      auto* gallery = window.findChild<hv::widgets::ViewGallery*>();
      QVERIFY(gallery && gallery->jointCount() == 21);
      QCOMPARE(gallery->jointName(0), QString("手腕"));
      QCOMPARE(gallery->jointName(4), QString("拇指指尖"));
      auto* metrics = window.findChild<hv::widgets::MetricsWidget*>();
      QTRY_VERIFY(metrics && !metrics->series().empty());
      vtkStringArray* ticks = metrics->jointNameAxis()->GetTickLabels();
      QVERIFY(ticks && ticks->GetNumberOfValues() > 0);
      QVERIFY2(QString::fromStdString(ticks->GetValue(0)).contains(han), ticks->GetValue(0).c_str());
    }
    // A language we do not ship and English itself leave the source strings.
    QCOMPARE(hv::studio::StudioTranslator::install(app, QLocale("de_DE")), QString());
    QCOMPARE(hv::studio::StudioTranslator::install(app, QLocale("en_GB")), QString());
    hv::studio::MainWindow english;
    QCOMPARE(english.menuBar()->actions().first()->text(), QString("&File"));
  }

  void languageMenuRemembersTheChoiceAndTheCommandLineWins() {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    auto* chinese = window.findChild<QAction*>("language_zh_CN");
    QVERIFY(chinese);
    QCOMPARE(chinese->text(), QString("简体中文 (zh_CN)"));  // each language under its own name
    chinese->trigger();
    QCOMPARE(hv::studio::StudioTranslator::chosenLocale().name(), QString("zh_CN"));
    QCOMPARE(hv::studio::StudioTranslator::chosenLocale("en").language(), QLocale::English);
    window.findChild<QAction*>("language_system")->trigger();
    QCOMPARE(hv::studio::StudioTranslator::chosenLocale(), QLocale());
  }

  // The .ts file holds every string the sources mark for translation, each one translated: lupdate run on
  // today's sources adds nothing unfinished to a copy of it.
  void chineseTranslationIsCompleteAndCurrent() {
    const QString ts = dir_.filePath("handview_zh_CN.ts");
    QFile::remove(ts);
    QVERIFY(QFile::copy(HV_STUDIO_TS, ts));
    QFile::setPermissions(ts, QFile::ReadOwner | QFile::WriteOwner);
    QStringList arguments;
    // Every translated string lives in the studio or in hv_widgets.
    for (const char* folder : {"/app/studio", "/widgets"}) {
      QDirIterator files(QString(HV_SOURCE_DIR) + folder, {"*.cpp", "*.h"}, QDir::Files, QDirIterator::Subdirectories);
      while (files.hasNext()) arguments << files.next();
    }
    // The include paths the build gives, so that lupdate resolves each class's namespace (its context).
    for (const char* folder : {"/app/studio", "/widgets/include", "/core/include", "/io/include"}) {
      arguments << "-I" << QString(HV_SOURCE_DIR) + folder;
    }
    arguments << "-ts" << ts << "-target-language"
              << "zh_CN"
              << "-no-obsolete"
              << "-locations"
              << "none";
    QProcess lupdate;
    // Under the sanitizers this test runs with ASan's runtime preloaded (tests/CMakeLists.txt): lupdate,
    // not ours, must not inherit it.
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove("LD_PRELOAD");
    lupdate.setProcessEnvironment(environment);
    lupdate.start(HV_LUPDATE, arguments);
    QVERIFY(lupdate.waitForFinished(120000));
    QCOMPARE(lupdate.exitCode(), 0);
    QFile file(ts);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    QVERIFY(text.count("<message>") > 200);
    QVERIFY2(!text.contains("type=\"unfinished\""),
             "strings without a zh_CN translation: run the "
             "update_translations target and translate the new entries in translations/");
  }

  void studioLoadsNoQt5() {
    QProcess ldd;
    ldd.start("ldd", {HV_STUDIO_BINARY});
    QVERIFY(ldd.waitForFinished(30000));
    const QByteArray libraries = ldd.readAllStandardOutput();
    QVERIFY(libraries.contains("libQt6Widgets"));
    QVERIFY2(!libraries.contains("libQt5"), libraries.constData());
    QVERIFY2(!libraries.contains("not found"), libraries.constData());
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "StudioTest.moc"
