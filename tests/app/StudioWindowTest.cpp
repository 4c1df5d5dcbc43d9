// The studio's window as a user works it: teaching and presenter modes that give the layout back,
// playback that plays every frame, the status line, the help, and the small things a user trips over
// (recent files, dialog folders, frame numbers, tag names, the two-view placement message, the size of
// a --screenshot).
#include "../widgets/WidgetTestData.h"
#include "MainWindow.h"
#include "StatusReporter.h"
#include "StudioTranslator.h"
#include "behaviors/PlaybackBehavior.h"
#include "behaviors/WindowStateBehavior.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/FrameInfoPanel.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/VtkViewWidget.h"
#include "reactions/DialogFolder.h"
#include "reactions/ExportScreenshotReaction.h"
#include "reactions/RecentFilesReaction.h"
#include "reactions/ReseedHandReaction.h"
#include "reactions/ShortcutsReaction.h"
#include "reactions/UserGuideReaction.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <QToolButton>
#include <QTranslator>
#include <cstdio>
#include <functional>
#include <set>

class StudioWindowTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  QString recording(const QString& name, int frames) {
    const QString path = dir_.filePath(name);
    if (!QFile::exists(path)) {
      const auto source = hv::openRecording("synth:7:" + std::to_string(frames));
      hv::HandViewRecording::write(path.toStdString(), "window test " + name.toStdString(), frames,
                                   [&](int i) { return source->frame(i); });
    }
    return path;
  }
  QString tinyModel() { return hv::widgets::test::tinyModel(dir_); }
  bool open(hv::studio::MainWindow& window, const QString& path, QSize size = {1280, 800}) {
    window.setBatchMode(true);
    window.resize(size);
    window.show();
    return QTest::qWaitForWindowExposed(&window) && window.openModel(tinyModel()) && window.openRecording(path);
  }
  static QAction* action(QWidget& window, const char* name) { return window.findChild<QAction*>(name); }
  static QSize dockSize(QWidget& window, const char* name) { return window.findChild<QDockWidget*>(name)->size(); }
  static void settle() {
    for (int i = 0; i < 3; ++i) {
      QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
      QCoreApplication::processEvents();
    }
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewWindowTests");  // keep the user's settings out of it
    QVERIFY(dir_.isValid());
    QSettings().clear();
  }

  // Teaching mode takes room from the other docks while it is on; off, they are as they were, and a
  // window closed while it is on saves the layout from before it.
  void teachingModeGivesTheLayoutBack() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("taught", 3)));
    settle();
    const QSize metrics = dockSize(window, "metricsDock"), selection = dockSize(window, "selectionDock");
    const QByteArray before = window.saveState();
    QAction* teaching = action(window, "teachingMode");
    QVERIFY(teaching && teaching->isCheckable());
    teaching->setChecked(true);
    settle();
    QVERIFY(window.findChild<QDockWidget*>("pipelineDock")->isVisible());
    // The docks a lecture does not use give the strip their room.
    for (const char* name : {"frameDock", "metricsDock", "annotationDock"})
      QVERIFY2(!window.findChild<QDockWidget*>(name)->isVisible(), name);
    QVERIFY(window.findChild<QDockWidget*>("selectionDock")->isVisible());
    QCOMPARE(window.size(), QSize(1280, 800));  // the strip does not grow the window
    QVERIFY(window.windowStateBehavior()->inTemporaryLayout());
    QCOMPARE(window.windowStateBehavior()->userState(), before);
    teaching->setChecked(false);
    settle();
    QVERIFY(!window.findChild<QDockWidget*>("pipelineDock")->isVisible());
    QCOMPARE(dockSize(window, "metricsDock"), metrics);
    QCOMPARE(dockSize(window, "selectionDock"), selection);

    const QByteArray without = window.saveState();
    teaching->setChecked(true);  // closed while teaching: what is saved is the layout without the strip
    settle();
    QVERIFY(window.close());
    QCOMPARE(QSettings().value("window/state").toByteArray(), without);
  }

  // Presenter mode: full screen, larger type, the desk-only docks away; leaving it restores all of it.
  void presenterModeEnlargesAndRestores() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("presented", 3), {1200, 800}));
    settle();
    const QRect placed = window.geometry();
    const QFont font = QApplication::font();
    QAction* presenter = action(window, "presenterMode");
    QVERIFY(presenter);
    QCOMPARE(presenter->shortcut(), QKeySequence(Qt::Key_F11));
    presenter->setChecked(true);
    settle();
    QVERIFY(window.isFullScreen() || (window.windowState() & Qt::WindowFullScreen));
    QVERIFY2(QApplication::font().pointSizeF() > 1.5 * font.pointSizeF(),
             qPrintable(QString::number(QApplication::font().pointSizeF())));
    QVERIFY(window.findChild<QLabel*>("selectionResult")->fontMetrics().height() > QFontMetrics(font).height() * 1.4);
    QVERIFY(!window.findChild<QDockWidget*>("frameDock")->isVisible());
    QVERIFY(window.findChild<QDockWidget*>("galleryDock")->isVisible());
    action(window, "teachingMode")->setChecked(true);  // a lecture: the strip in presenter mode
    settle();
    QVERIFY(window.findChild<QDockWidget*>("pipelineDock")->isVisible());
    presenter->setChecked(false);
    settle();
    QCOMPARE(QApplication::font(), font);
    QVERIFY(!(window.windowState() & Qt::WindowFullScreen));
    QVERIFY(!window.findChild<QDockWidget*>("frameDock")->isVisible());  // teaching mode, still on, puts it aside
    // Where it was, too (it once came back 20 px lower).
    QTRY_COMPARE(window.geometry().topLeft(), placed.topLeft());
    QTRY_VERIFY2(window.size() == QSize(1200, 800), qPrintable(QString("%1x%2, at least %3x%4")
                                                                   .arg(window.width())
                                                                   .arg(window.height())
                                                                   .arg(window.minimumSizeHint().width())
                                                                   .arg(window.minimumSizeHint().height())));
    // Teaching mode, still on, stays; ending it too gives the first layout back.
    QVERIFY(window.findChild<QDockWidget*>("pipelineDock")->isVisible());
    action(window, "teachingMode")->setChecked(false);
    settle();
    QVERIFY(!window.findChild<QDockWidget*>("pipelineDock")->isVisible());
    QVERIFY(window.findChild<QDockWidget*>("frameDock")->isVisible());
    QVERIFY(window.findChild<QDockWidget*>("metricsDock")->isVisible());
    QTRY_COMPARE(window.size(), QSize(1200, 800));
  }

  // The virtual views keep their share of a window that grows (a 2560-pixel screen, a projector's full
  // screen), in the rig's 5 x 5 grid with pictures that grow with it; the window made small again gives
  // the gallery its width back. A width the user drags is the one that grows from then on.
  void galleryKeepsItsShareOfAGrowingWindow() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("wide", 3), {1280, 800}));
    settle();
    auto* gallery = window.findChild<hv::widgets::ViewGallery*>();
    QVERIFY(gallery);
    const int first = dockSize(window, "galleryDock").width();
    const int firstSide = gallery->cellLayout(0).image.width();
    auto resized = [&](QSize size) {
      window.resize(size);
      // (A size the window did not take shows as a gallery width that matches nothing.)
      const bool taken = QTest::qWaitFor([&] { return window.size() == size; });
      QTest::qWait(20);
      settle();
      return taken ? dockSize(window, "galleryDock").width() : -1;
    };
    int wide = resized({2560, 1440});
    QVERIFY2(std::abs(wide - 2 * first) <= 4, qPrintable(QString("%1 px, at 1280: %2").arg(wide).arg(first)));
    QCOMPARE(gallery->columns(), 5);
    QVERIFY2(
        gallery->cellLayout(0).image.width() > 2 * firstSide * 9 / 10,
        qPrintable(QString("pictures of %1 px, at 1280: %2").arg(gallery->cellLayout(0).image.width()).arg(firstSide)));
    QCOMPARE(resized({1280, 800}), first);
    window.resizeDocks({window.findChild<QDockWidget*>("galleryDock")}, {first + 80}, Qt::Horizontal);
    settle();
    const int dragged = dockSize(window, "galleryDock").width();
    QVERIFY(dragged > first);
    wide = resized({1920, 800});
    QVERIFY2(std::abs(wide - dragged * 1920 / 1280) <= 4, qPrintable(QString("%1 px from %2").arg(wide).arg(dragged)));
    QCOMPARE(resized({1280, 800}), dragged);
  }

  // A first start (no saved layout) on a large screen gives the gallery the share it has in the default
  // window, not the 420 pixels of its size hint: at 1920x1200 it was a narrow strip of tiny pictures.
  // The default window itself is the pictures' and baselines' 1280x800 where the screen has the room
  // (it was 1200x800, and the gallery 394 px there, under its size hint).
  void firstStartGivesTheGalleryItsShare() {
    QSettings().clear();
    {
      hv::studio::MainWindow first;
      const QSize screen = first.screen()->availableGeometry().size();
      QCOMPARE(first.size(), QSize(1280, 800).boundedTo(screen));
      first.setBatchMode(true);
      first.show();
      QVERIFY(QTest::qWaitForWindowExposed(&first));
      settle();
      if (screen.width() >= 1280) {
        const int width = dockSize(first, "galleryDock").width();
        QVERIFY2(std::abs(width - 420) <= 2, qPrintable(QString("%1 px").arg(width)));
      }
      first.hide();
    }
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("first", 3), {1920, 1200}));
    QTest::qWait(20);
    settle();
    const int width = dockSize(window, "galleryDock").width();
    QVERIFY2(std::abs(width - 420 * 1920 / 1280) <= 4, qPrintable(QString("%1 px").arg(width)));
  }

  // A window made larger by the user (as a window manager resizes it, the events as they come) leaves no
  // blank room under the selection's panel: it goes to the metrics below. It once stayed, 140 px of it
  // at 1920x1200, while the annotation tools below scrolled.
  void aLargerWindowGivesTheSelectionsSpareRoomBelow() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("larger", 3), {1280, 800}));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    QTest::qWait(200);
    auto* scroll = qobject_cast<QScrollArea*>(window.findChild<QDockWidget*>("selectionDock")->widget());
    QVERIFY(scroll && scroll->widget());
    auto blank = [&] {
      QWidget* panel = scroll->widget();
      return scroll->viewport()->height() - panel->heightForWidth(scroll->viewport()->width());
    };
    window.resize(1920, 1200);
    QTRY_COMPARE(window.size(), QSize(1920, 1200));
    QTest::qWait(300);
    QVERIFY2(blank() <= 2, qPrintable(QString("%1 blank px under the selection").arg(blank())));
  }

  // The autosaved annotations are offered back over the window with the recording in it: the question
  // once came over a Frame dock still saying that no recording was open.
  void recoveryIsOfferedOverTheOpenedRecording() {
    const QString path = recording("recovered", 3);
    {
      hv::studio::MainWindow window;
      QVERIFY(open(window, path));
      hv::FrameAnnotation note = window.document()->annotations()->frame(0);
      note.note = "not saved";
      window.document()->annotations()->change(0, note, "note");
      QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(window.document()->annotations()->autosavePath()), 10000);
      window.hide();  // gone without closing, as in a crash: the autosave stays
    }
    hv::studio::MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window) && window.openModel(tinyModel()));
    QString behind;
    bool asked = false;
    std::function<void()> answer = [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        asked = true;
        behind = window.findChild<hv::widgets::FrameInfoPanel*>("frameInfo")->text();
        box->button(QMessageBox::No)->click();
        return;
      }
      QTimer::singleShot(20, &window, answer);
    };
    QTimer::singleShot(20, &window, answer);
    QVERIFY(window.openRecording(path));
    QVERIFY(asked);
    QVERIFY2(!behind.contains("No recording open") && behind.contains("frame 1 of 3"), qPrintable(behind));
  }

  // Presenter and teaching mode in any order (F11 and Ctrl+T pressed as the row's keys say): once both
  // have ended, the layout from before the first is back exactly, every dock at the size it had, not at
  // the sizes that presenter mode's larger type asked for.
  void temporaryLayoutsGiveTheLayoutBackInAnyOrder_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<QString>("keys");
    for (const QSize size : {QSize(1280, 800), QSize(1200, 800)}) {
      const QString at = QString(" at %1x%2").arg(size.width()).arg(size.height());
      QTest::newRow(qPrintable("presenter" + at)) << size << "PP";
      QTest::newRow(qPrintable("teaching inside presenter" + at)) << size << "PTTP";
      QTest::newRow(qPrintable("presenter inside teaching" + at)) << size << "TPPT";
      QTest::newRow(qPrintable("presenter first, ended first" + at)) << size << "PTPT";
      QTest::newRow(qPrintable("teaching first, ended first" + at)) << size << "TPTP";
    }
  }
  void temporaryLayoutsGiveTheLayoutBackInAnyOrder() {
    QFETCH(QSize, size);
    QFETCH(QString, keys);
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("lectured", 3), size));
    // The layout to come back to is the one with the frame's analysis in its docks (the selection's
    // result takes more lines than "Analysing…").
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    settle();
    QTest::qWait(50);
    settle();
    auto docks = [&] {
      QStringList out;
      for (const char* name : {"galleryDock", "frameDock", "selectionDock", "metricsDock", "timelineDock"}) {
        auto* dock = window.findChild<QDockWidget*>(name);
        out << QString("%1 %2x%3%4")
                   .arg(name)
                   .arg(dock->width())
                   .arg(dock->height())
                   .arg(dock->isVisible() ? "" : " hidden");
      }
      return out.join(", ");
    };
    const QString before = docks();
    const QByteArray state = window.saveState();
    // (the metrics and the annotation tools share a tabbed dock: one of them is shown)
    const bool metricsShown = window.findChild<QDockWidget*>("metricsDock")->isVisible(),
               annotationShown = window.findChild<QDockWidget*>("annotationDock")->isVisible();
    // Meanwhile each step shows the docks of the modes then on: presenter mode puts the frame's details
    // and the annotation tools aside, teaching mode those and the metrics, for its strip.
    for (int k = 0; k < keys.size(); ++k) {
      QAction* mode = action(window, keys[k] == 'P' ? "presenterMode" : "teachingMode");
      mode->setChecked(!mode->isChecked());
      settle();
      const bool presenting = action(window, "presenterMode")->isChecked(),
                 teaching = action(window, "teachingMode")->isChecked();
      const QString at = QString("after %1").arg(keys.left(k + 1));
      auto visible = [&](const char* name) { return window.findChild<QDockWidget*>(name)->isVisible(); };
      QVERIFY2(visible("frameDock") == !(presenting || teaching), qPrintable(at));
      QVERIFY2(visible("annotationDock") == (annotationShown && !presenting && !teaching), qPrintable(at));
      QVERIFY2(visible("metricsDock") == (metricsShown && !teaching), qPrintable(at));
      QVERIFY2(visible("pipelineDock") == teaching, qPrintable(at));
      QVERIFY2(visible("galleryDock") && visible("selectionDock"), qPrintable(at));
    }
    QVERIFY(!window.windowStateBehavior()->inTemporaryLayout());
    QTRY_COMPARE(window.size(), size);
    settle();
    QCOMPARE(docks(), before);
    QCOMPARE(window.saveState(), state);
  }

  // Play on frames not analysed yet: every frame in order, each analysed before it is shown (the frame
  // before stays on screen whole meanwhile), and the rate shown says so; the second time round they are
  // kept and the rate says "playing". How fast they play
  // (the issue asks 20 frames/s) is the scene benchmark's to measure (bench/SceneViewBench.cpp), not a
  // timed test's.
  void playsEveryFrameAndSaysHowFast() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("played", 12), {1280, 800}));
    hv::widgets::StudioDocument* document = window.document();
    QTRY_VERIFY_WITH_TIMEOUT(document->currentAnalysis() != nullptr, 120000);
    auto* play = window.findChild<QToolButton*>("play");
    auto* rate = window.findChild<QLabel*>("playbackRate");
    auto* playback = window.findChild<hv::studio::PlaybackBehavior*>();
    QVERIFY(play && rate && playback);
    std::vector<int> shown;
    std::vector<bool> analysed;
    QStringList rates;
    connect(playback, &hv::studio::PlaybackBehavior::frameShown, this, [&](int index) {
      shown.push_back(index);
      analysed.push_back(document->analysis(index) != nullptr);
      rates << rate->text();
    });
    // Space plays and pauses, as the button says.
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    // (A button's shortcut clicks it a moment later, as a click that it shows.)
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
    QTRY_VERIFY(play->isChecked());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
    QTRY_VERIFY2(!play->isChecked(), "Space did not pause playback");
    document->goToFrame(0);  // back to where the round below starts
    QTRY_VERIFY(document->currentAnalysis() != nullptr);
    shown.clear();
    analysed.clear();
    rates.clear();
    // What the window shows at every frame change: the new frame with its views, or the frame before.
    std::vector<int> blank;
    QStringList waitingRates;
    const QMetaObject::Connection watch =
        connect(document, &hv::widgets::StudioDocument::frameChanged, this, [&](int index) {
          if (!document->analysed(index)) blank.push_back(index);
        });
    const QMetaObject::Connection waiting =
        connect(document, &hv::widgets::StudioDocument::analysingChanged, this, [&](bool busy) {
          if (busy && play->isChecked()) waitingRates << rate->text() + " / " + window.statusBar()->currentMessage();
        });
    play->click();
    QVERIFY(play->isChecked());
    QTRY_VERIFY_WITH_TIMEOUT(shown.size() >= 11, 180000);  // frames 1 ... 11, each analysed as reached
    disconnect(watch);
    disconnect(waiting);
    for (size_t k = 0; k < shown.size(); ++k) {
      QCOMPARE(shown[k], (static_cast<int>(k) + 1) % 12);
      QVERIFY(analysed[k]);  // shown with its analysis, never before it
    }
    QVERIFY2(blank.empty(), qPrintable(QString("%1 frames shown before their analysis").arg(blank.size())));
    // While the next frame is analysed, the rate label says which, and so does the status bar (which once
    // named the frame shown, the one before).
    QVERIFY2(waitingRates.contains("analysing frame 3\u2026 / Analysing frame 3\u2026"),
             qPrintable(waitingRates.join(" | ")));
    QVERIFY2(rates.last().startsWith("analysing as it plays"), qPrintable(rates.join(" | ")));
    // Round again (Loop is on): now every frame is kept.
    shown.clear();
    rates.clear();
    QTRY_VERIFY_WITH_TIMEOUT(shown.size() >= 13, 60000);
    play->click();
    QVERIFY(!play->isChecked());
    for (size_t k = 1; k < shown.size(); ++k) QCOMPARE(shown[k], (shown[k - 1] + 1) % 12);
    QVERIFY2(rates.last().startsWith("playing"), qPrintable(rates.join(" | ")));
    std::printf("playback of kept frames at 1280x800: %s\n", qPrintable(rates.last()));
    QElapsedTimer step;  // where a kept frame's time goes: the document and its widgets, then the paint
    step.start();
    document->goToFrame(3);
    const qint64 documentMs = step.restart();
    QCoreApplication::processEvents();
    std::printf("a kept frame: goToFrame %lld ms, repaint %lld ms\n", static_cast<long long>(documentMs),
                static_cast<long long>(step.elapsed()));
    QVERIFY2(playback->framesPerSecond() > 0, qPrintable(rates.last()));
  }

  // A status message is news: gone when the frame changes, and after a while on its own.
  void statusMessagesDoNotGoStale() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("status", 3)));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    window.reporter()->status("about frame 1");
    QCOMPARE(window.statusBar()->currentMessage(), QString("about frame 1"));
    window.document()->goToFrame(1);
    QVERIFY(!window.statusBar()->currentMessage().contains("about frame 1"));
    QTRY_VERIFY_WITH_TIMEOUT(window.document()->currentAnalysis() != nullptr, 120000);
    window.reporter()->status("a passing remark");
    QTRY_VERIFY_WITH_TIMEOUT(window.statusBar()->currentMessage().isEmpty(), 15000);
  }

  // Saving a screenshot says where it went and how large it is.
  void screenshotIsConfirmed() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("shot", 3)));
    auto* reaction = window.findChild<hv::studio::ExportScreenshotReaction*>();
    QVERIFY(reaction);
    const QString path = dir_.filePath("window.png");
    QVERIFY(reaction->save(path, hv::studio::ExportScreenshotReaction::Capture::Window));
    const QString message = window.statusBar()->currentMessage();
    QVERIFY2(message.contains(path) && message.contains("Saved"), qPrintable(message));
    QVERIFY2(message.contains(QString("%1 \u00d7 %2").arg(window.width()).arg(window.height())), qPrintable(message));
  }

  // One recording is one entry in Open Recent, however its path was written.
  void recentFilesListARecordingOnce() {
    QSettings().remove("recentFiles");
    const QString demo = recording("recent", 2);
    const QString relative = QDir::current().relativeFilePath(demo);
    hv::studio::RecentFilesReaction::remember(demo);
    hv::studio::RecentFilesReaction::remember(demo + "/");
    hv::studio::RecentFilesReaction::remember(relative);
    hv::studio::RecentFilesReaction::remember(dir_.filePath("./recent/../recent"));
    QCOMPARE(hv::studio::RecentFilesReaction::files(), QStringList{QFileInfo(demo).canonicalFilePath()});
    // A list an older studio saved with the same recording twice shows it once.
    QSettings().setValue("recentFiles", QStringList{demo, demo + "/"});
    QCOMPARE(hv::studio::RecentFilesReaction::files().size(), 1);
  }

  // File dialogs start where the user was, not in the working directory.
  void fileDialogsStartInTheRecordingsOrTheLastFolder() {
    QSettings().remove("dialogFolders");
    hv::studio::MainWindow window;
    const QString path = recording("dialogs", 2);
    QVERIFY(open(window, path));
    using hv::studio::DialogFolder;
    QCOMPARE(DialogFolder::start("screenshot", window.document(), "x.png"), QDir(path).filePath("x.png"));
    QCOMPARE(DialogFolder::start("recording", window.document()), QFileInfo(path).absolutePath());
    QVERIFY(DialogFolder::start("screenshot", window.document()) != QDir::currentPath());
    const QString elsewhere = dir_.filePath("shots");
    QVERIFY(QDir().mkpath(elsewhere));
    DialogFolder::remember("screenshot", elsewhere + "/first.png");
    QCOMPARE(DialogFolder::start("screenshot", window.document(), "x.png"), elsewhere + "/x.png");
    QCOMPARE(DialogFolder::start("results", window.document()), path);  // each kind its own
    QCOMPARE(DialogFolder::start("model", nullptr), QDir::homePath());
  }

  // People count frames from 1: the window's title and the frame panel agree with the frame box.
  void framesAreNumberedFromOne() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("numbered", 3)));
    window.document()->goToFrame(1);
    QVERIFY2(window.windowTitle().contains("frame 2 of 3"), qPrintable(window.windowTitle()));
    const QString info = window.findChild<QLabel*>("frameInfo")->text();
    QVERIFY2(info.contains("frame 2 of 3") && !info.contains("frame 1 "), qPrintable(info));
    QVERIFY(window.document()->frame().name.find("frame 1") != std::string::npos);  // the recording's own, 0-based
  }

  // Placing a joint from two views names the two views clicked.
  void placementNamesBothViews() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("placed", 2), {1500, 1000}));
    auto* gallery = window.findChild<hv::widgets::ViewGallery*>();
    QTRY_VERIFY_WITH_TIMEOUT(gallery->geometry().has_value(), 120000);
    window.findChild<QPushButton*>("startFromTruth")->click();
    const Eigen::Vector3d target = window.document()->frame().groundTruthXyzMm->row(8).transpose();
    const hv::ViewGeometry geometry = *gallery->geometry();
    window.findChild<hv::widgets::AnnotationPanel*>()->selectJoint(8);
    window.findChild<QPushButton*>("placeInTwoViews")->click();
    for (int view : {6, 18}) {
      QTest::mouseClick(gallery, Qt::LeftButton, {},
                        gallery->widgetPosition(view, geometry.originalXyzToCrop(view, target).head<2>()).toPoint());
    }
    const QString status = window.findChild<QLabel*>("annotationStatus")->text();
    QVERIFY2(status.contains("views 6 and 18"), qPrintable(status));
  }

  // The default tags go through the translator; what is stored stays the English tag.
  void defaultTagsGoThroughTheTranslator() {
    struct Pirate : QTranslator {
      QString translate(const char* context, const char* source, const char*, int) const override {
        return QByteArray(context) == "hv::widgets::AnnotationPanel" && QByteArray(source) == "occlusion"
                   ? QStringLiteral("hidden, arr")
                   : QString();
      }
    } pirate;
    QCOMPARE(hv::widgets::AnnotationPanel::tagDisplayName("occlusion"), QString("occlusion"));
    QCoreApplication::installTranslator(&pirate);
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("tagged", 2)));
    auto* tags = window.findChild<QListWidget*>("annotationTags");
    QVERIFY(tags && tags->count() > 0);
    QCOMPARE(tags->item(0)->text(), QString("hidden, arr"));
    QCOMPARE(tags->item(0)->data(Qt::UserRole).toString(), QString("occlusion"));
    tags->item(0)->setCheckState(Qt::Checked);
    QCOMPARE(window.document()->annotations()->frame(0).tags, std::set<std::string>{"occlusion"});
    QCoreApplication::removeTranslator(&pirate);
  }

  // ... and the shipped Chinese translation has them (until lupdate and a translator have been at the
  // new strings, this one fails, as the translation test of hv_app_studio_test does).
  void defaultTagsAreTranslated() {
    hv::studio::StudioTranslator::install(*qApp, QLocale("zh_CN"));
    struct BackToEnglish {
      ~BackToEnglish() { hv::studio::StudioTranslator::uninstall(*qApp); }
    } guard;
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("tagged", 2)));
    auto* tags = window.findChild<QListWidget*>("annotationTags");
    QVERIFY(tags && tags->count() > 0);
    QCOMPARE(tags->item(0)->data(Qt::UserRole).toString(), QString("occlusion"));
    QVERIFY2(tags->item(0)->text() != "occlusion", qPrintable(tags->item(0)->text()));
  }

  // Help: the shortcuts dialog is the window's actions; the user guide opens with its pictures.
  void helpListsTheShortcutsAndOpensTheGuide() {
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("helped", 2)));
    const auto entries = hv::studio::ShortcutsReaction::entries(&window);
    auto listed = [&](const QKeySequence& key) {
      for (const auto& e : entries) {
        if (e.keys.split(", ").contains(key.toString(QKeySequence::NativeText))) return true;
      }
      return false;
    };
    int expected = 0;
    for (QAction* a : window.findChildren<QAction*>()) {
      if (a->shortcut().isEmpty() || !a->isVisible()) continue;
      ++expected;
      QVERIFY2(listed(a->shortcut()), qPrintable(a->text() + " " + a->shortcut().toString()));
    }
    QVERIFY(expected >= 10);
    QVERIFY(listed(QKeySequence(Qt::Key_Space)));  // Play, a button's own key
    QVERIFY(listed(QKeySequence(Qt::Key_F11)));
    QAction* keys = nullptr;
    QAction* guide = nullptr;
    for (QAction* a : window.findChildren<QAction*>()) {
      if (a->text().remove('&') == "Keyboard Shortcuts") keys = a;
      if (a->text().remove('&') == "User Guide") guide = a;
    }
    QVERIFY(keys && guide);
    keys->trigger();
    auto* table = window.findChild<QTableWidget*>("shortcutsTable");
    QVERIFY(table);
    QCOMPARE(table->rowCount(), static_cast<int>(entries.size()));
    guide->trigger();
    auto* browser = window.findChild<QTextBrowser*>("userGuideText");
    QVERIFY(browser);
    QVERIFY2(browser->toPlainText().contains("HandView Studio"), qPrintable(browser->toPlainText().left(200)));
    const QVariant picture = browser->loadResource(QTextDocument::ImageResource, QUrl("qrc:/guide/images/studio.png"));
    QVERIFY(!picture.isNull());
    // Its pictures (1280 pixels wide) fit the viewer: nothing to scroll sideways, at its size or narrower.
    QWidget* dialog = browser->window();
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    for (const int width : {dialog->width(), 600}) {
      dialog->resize(width, dialog->height());
      QTRY_COMPARE(dialog->width(), width);
      QApplication::processEvents();
      QVERIFY2(browser->horizontalScrollBar()->maximum() == 0,
               qPrintable(QString("%1 pixels to scroll sideways at %2 wide")
                              .arg(browser->horizontalScrollBar()->maximum())
                              .arg(width)));
    }
  }

  // Analysis › Hand Locator: the ground truth where labelled (the frame dock says so), the automatic
  // locator (the dock says so, and how far its centre is from the ground truth's), and a file of centres
  // (each frame's crop where its line puts it); a file too short for the recording is refused and the
  // locator stays.
  void locatorIsChosenAndShown() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("located", 3)));
    hv::widgets::StudioDocument& document = *window.document();
    auto* info = window.findChild<QLabel*>("frameInfo");
    QVERIFY(info && hv::widgets::test::waitForAnalysis(document, 0));
    QTRY_VERIFY2(info->text().contains("centred on the ground truth"), qPrintable(info->text()));
    QVERIFY(action(window, "locatorTruth")->isChecked());
    const hv::DepthFrame& frame = document.frame();
    const Eigen::Vector3d truth = hv::HandLocator::fromGroundTruth(frame, hv::JointLayout::byName(frame.layoutName));
    QVERIFY((document.currentAnalysis()->crop.centreUvd - truth).norm() < 1e-9);

    action(window, "locatorAutomatic")->trigger();
    QCOMPARE(document.analyzerOptions().locator, hv::LocatorMode::Automatic);
    QVERIFY(action(window, "locatorAutomatic")->isChecked());
    QVERIFY(hv::widgets::test::waitForAnalysis(document, 0));
    QTRY_VERIFY2(info->text().contains("centred automatically") && info->text().contains("mm from the ground truth"),
                 qPrintable(info->text()));
    QVERIFY((document.currentAnalysis()->crop.centreUvd - truth).norm() > 1e-6);

    // Every frame's crop 8 pixels right of its ground-truth centre, in V2V-PoseNet's world coordinates.
    const QString centres = dir_.filePath("located-centres.txt");
    {
      QFile file(centres);
      QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
      for (int i = 0; i < document.frameCount(); ++i) {
        const hv::DepthFrame f = document.recording()->frame(i);
        const Eigen::Vector3d c =
            hv::HandLocator::fromGroundTruth(f, hv::JointLayout::byName(f.layoutName)) + Eigen::Vector3d(8, 0, 0);
        const double x = (c.x() - f.intrinsics.width / 2.0) * c.z() / f.intrinsics.fx;
        const double y = (f.intrinsics.height / 2.0 - c.y()) * c.z() / f.intrinsics.fy;
        file.write(QString("%1 %2 %3\n").arg(x, 0, 'f', 6).arg(y, 0, 'f', 6).arg(c.z(), 0, 'f', 6).toUtf8());
      }
    }
    QVERIFY(window.setLocator("file:" + centres));
    QVERIFY(action(window, "locatorFile")->isChecked());
    QVERIFY(hv::widgets::test::waitForAnalysis(document, 0));
    QVERIFY((document.currentAnalysis()->crop.centreUvd - (truth + Eigen::Vector3d(8, 0, 0))).norm() < 1e-3);
    QTRY_VERIFY2(info->text().contains("centre file located-centres.txt"), qPrintable(info->text()));

    const QString shortFile = dir_.filePath("short-centres.txt");
    {
      QFile file(shortFile);
      QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
      file.write("10 20 400\n");
    }
    QVERIFY(!window.setLocator("file:" + shortFile));
    QCOMPARE(QString::fromStdString(document.analyzerOptions().centreFile), centres);
    QVERIFY(action(window, "locatorFile")->isChecked());
    QVERIFY(window.setLocator("default"));
    QVERIFY(action(window, "locatorTruth")->isChecked());
  }

  // Analysis › Click the Hand: a click on the hand's points in the scene centres the frame's crop on the
  // surface there (whatever the locator), the frame dock says so, and the automatic locator follows the
  // hand from it into the next frame.
  void clickOnTheHandReseedsTheCrop() {
    QSettings().clear();
    hv::studio::MainWindow window;
    QVERIFY(open(window, recording("seeded", 3)));
    hv::widgets::StudioDocument& document = *window.document();
    QVERIFY(window.setLocator("auto"));
    QVERIFY(hv::widgets::test::waitForAnalysis(document, 0));
    hv::widgets::SceneView& scene = *window.sceneView();
    QTRY_VERIFY(scene.isVisible() && scene.width() > 200);
    scene.grabImage();
    // Where the scene draws the ground truth's centre: a pixel on the palm.
    const hv::DepthFrame frame = document.frame();
    const Eigen::Vector3d truth = hv::HandLocator::fromGroundTruth(frame, hv::JointLayout::byName(frame.layoutName));
    const Eigen::Vector3d palm = frame.intrinsics.uvdToXyz(truth);
    vtkRenderer* renderer = scene.renderer();
    double e[16];
    vtkMatrix4x4::DeepCopy(
        e, renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
    const double w = e[12] * palm.x() + e[13] * palm.y() + e[14] * palm.z() + e[15];
    const double nx = (e[0] * palm.x() + e[1] * palm.y() + e[2] * palm.z() + e[3]) / w;
    const double ny = (e[4] * palm.x() + e[5] * palm.y() + e[6] * palm.z() + e[7]) / w;
    const double ratio = scene.devicePixelRatioF();
    const QPoint at(int(std::lround((nx + 1) / 2 * renderer->GetSize()[0] / ratio)),
                    int(std::lround(scene.height() - (ny + 1) / 2 * renderer->GetSize()[1] / ratio)));
    const std::optional<QPoint> pixel = hv::studio::ReseedHandReaction::framePixelAt(scene, frame, at);
    QVERIFY(pixel);
    const Eigen::Vector3d picked = frame.intrinsics.uvdToXyz(
        Eigen::Vector3d(pixel->x(), pixel->y(), frame.depthMm[size_t(pixel->y()) * frame.width() + pixel->x()]));
    // On the hand (the point nearest the eye under the pointer: the palm or a finger in front of it).
    QVERIFY2((picked - palm).norm() < 60,
             qPrintable(QString("the click at the palm picked a point %1 mm beside it").arg((picked - palm).norm())));

    QAction* reseed = action(window, "reseedHand");
    QVERIFY(reseed && reseed->isEnabled());
    reseed->trigger();
    QVERIFY(reseed->isChecked());
    QTest::mouseClick(&scene, Qt::LeftButton, {}, at);
    QVERIFY(!reseed->isChecked());
    QVERIFY(document.handSeeded(0));
    QTRY_VERIFY_WITH_TIMEOUT(document.currentAnalysis() != nullptr, 60000);
    hv::HandLocator::Options options;
    options.cubeMm = document.bundle().info().cubeMm.x();
    const Eigen::Vector3d expected = hv::HandLocator(options).fromSeedPixel(frame, pixel->x(), pixel->y());
    QTRY_VERIFY((document.currentAnalysis()->crop.centreUvd - expected).norm() < 1e-6);
    auto* info = window.findChild<QLabel*>("frameInfo");
    QTRY_VERIFY2(info->text().contains("where you clicked"), qPrintable(info->text()));
    QVERIFY(!document.handSeeded(1));
    document.goToFrame(1);
    QVERIFY(hv::widgets::test::waitForAnalysis(document, 1));
    QTRY_VERIFY2(info->text().contains("centred automatically"), qPrintable(info->text()));
  }

  // handview-studio --locator: a name it does not know stops it with the reason; a known one runs.
  void locatorOnTheCommandLine() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    env.insert("HANDVIEW_MODEL", tinyModel());
    for (const QString& name : {QString("nearest"), QString("auto")}) {
      const QString out = dir_.filePath("located.png");
      QFile::remove(out);
      QProcess studio;
      studio.setProcessEnvironment(env);
      studio.start(HV_STUDIO_BINARY, QStringList{"--screenshot", out, "--locator", name, recording("located-cli", 2)});
      QVERIFY(studio.waitForFinished(180000));
      const QString errors = QString::fromLocal8Bit(studio.readAllStandardError());
      if (name == "auto") {
        QVERIFY2(studio.exitCode() == 0 && QFile::exists(out), qPrintable(errors));
      } else {
        QVERIFY2(studio.exitCode() != 0 && errors.contains("unknown hand locator 'nearest'"), qPrintable(errors));
      }
    }
  }

  // --screenshot gives exactly the size asked for, in Chinese and with the teaching strip too.
  void screenshotHasTheSizeAsked() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
    for (const QStringList& extra : {QStringList{"--language", "zh_CN"}, QStringList{"--teaching", "3"}}) {
      const QString out = dir_.filePath("sized.png");
      QFile::remove(out);
      QProcess studio;
      studio.setProcessEnvironment(env);
      studio.start(HV_STUDIO_BINARY,
                   QStringList{"--screenshot", out, "--size", "1024x640"} + extra + QStringList{recording("sized", 2)});
      QVERIFY(studio.waitForFinished(180000));
      const QString errors = QString::fromLocal8Bit(studio.readAllStandardError());
      QVERIFY2(studio.exitCode() == 0, qPrintable(errors));
      QVERIFY2(
          QImage(out).size() == QSize(1024, 640),
          qPrintable(
              QString("%1x%2 %3: %4").arg(QImage(out).width()).arg(QImage(out).height()).arg(extra.join(' '), errors)));
    }
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  StudioWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "StudioWindowTest.moc"
