// JointCorrectionTool with a real gallery and annotation panel: starting a correction from the fused
// estimate, the truth or the previous frame, dragging a joint in a view, and placing one from two clicks.
#include "WidgetTestData.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"
#include "hv/widgets/JointCorrectionTool.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/ViewGallery.h"
#include "hv/widgets/ViewInspector.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class JointCorrectionToolTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  int recordings_ = 0;

  struct Fixture {
    StudioDocument document;
    hv::widgets::ViewGallery gallery{&document};
    hv::widgets::AnnotationPanel panel{&document};
    hv::widgets::JointCorrectionTool tool{&document, &gallery, &panel};
    hv::widgets::AnnotationDocument* annotations() { return document.annotations(); }
  };
  bool setUp(Fixture& f) {
    f.gallery.resize(500, 500);
    f.gallery.show();
    if (!QTest::qWaitForWindowExposed(&f.gallery)) return false;
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, QString("correction-%1").arg(++recordings_), 3)))
      return false;
    return t::waitForAnalysis(f.document, 0) && QTest::qWaitFor([&] { return f.gallery.geometry().has_value(); });
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // The panel's start buttons: the fused estimate, the ground truth, the previous frame's correction (none
  // on the first frame: a problem, nothing changed); each start one undo step.
  void startsFromFusedTruthOrPrevious() {
    Fixture f;
    QVERIFY(setUp(f));
    QSignalSpy problem(&f.document, &StudioDocument::problem);
    f.panel.findChild<QPushButton*>("startFromPrevious")->click();
    QCOMPARE(problem.count(), 1);
    QVERIFY(!f.annotations()->frame(0).jointsXyzMm);
    f.panel.findChild<QPushButton*>("startFromFused")->click();
    QVERIFY(f.annotations()->frame(0).jointsXyzMm == f.document.currentEstimate()->xyzMm);
    QCOMPARE(f.annotations()->frame(0).jointsFrom, std::string("fused"));
    f.panel.findChild<QPushButton*>("startFromTruth")->click();
    QVERIFY(f.annotations()->frame(0).jointsXyzMm == *f.document.groundTruth());
    QCOMPARE(f.annotations()->undoStack()->count(), 2);
    f.document.goToFrame(1);
    QVERIFY(f.tool.start("previous"));
    QVERIFY(f.annotations()->frame(1).jointsXyzMm == f.annotations()->frame(0).jointsXyzMm);
    QCOMPARE(f.annotations()->frame(1).visible, f.annotations()->frame(0).visible);
  }

  // A drag in the gallery moves the joint under the mouse in that view at its depth there, one undo step a
  // drag, and selects the joint in the panel.
  void dragMovesTheJointUnderTheMouse() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(f.tool.start("truth"));
    const Eigen::MatrixX3d truth = *f.document.groundTruth();
    const hv::ViewGeometry geometry = *f.gallery.geometry();
    const int view = 7, joint = 9;
    const Eigen::Vector3d before = geometry.originalXyzToCrop(view, truth.row(joint).transpose());
    const QPoint from = f.gallery.widgetPosition(view, before.head<2>()).toPoint(), to = from + QPoint(8, 5);
    QTest::mousePress(&f.gallery, Qt::LeftButton, {}, from);
    QTest::mouseMove(&f.gallery, from + QPoint(4, 2));
    QTest::mouseMove(&f.gallery, to);
    QTest::mouseRelease(&f.gallery, Qt::LeftButton, {}, to);
    const Eigen::MatrixX3d& moved = *f.annotations()->frame(0).jointsXyzMm;
    const Eigen::Vector3d after = geometry.originalXyzToCrop(view, moved.row(joint).transpose());
    QVERIFY((after.head<2>() - f.gallery.cropPosition(to)->second).norm() < 1e-6);
    QVERIFY(std::abs(after.z() - before.z()) < 1e-9);
    for (int j = 0; j < 21; ++j) {
      if (j != joint) QVERIFY(moved.row(j) == truth.row(j));
    }
    QCOMPARE(f.annotations()->undoStack()->count(), 2);  // the start and the whole drag
    QCOMPARE(f.panel.selectedJoint(), joint);
    f.annotations()->undoStack()->undo();
    QVERIFY(*f.annotations()->frame(0).jointsXyzMm == truth);
  }

  // Placing: the selected joint goes where the rays of clicks in two views meet; clicking each view where
  // the ground truth joint is drawn puts it back on the truth.
  void placesAJointFromTwoViews() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(f.tool.start("fused"));
    const Eigen::MatrixX3d truth = *f.document.groundTruth();
    const hv::ViewGeometry geometry = *f.gallery.geometry();
    const int joint = 4;
    f.panel.selectJoint(joint);
    f.panel.setPlacing(true);
    for (int view : {6, 18}) {
      const Eigen::Vector3d uvd = geometry.originalXyzToCrop(view, truth.row(joint).transpose());
      // A click lands on a whole widget pixel: the ray misses the truth by up to half a pixel's width there.
      QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, f.gallery.widgetPosition(view, uvd.head<2>()).toPoint());
    }
    QVERIFY(!f.panel.placing());
    const Eigen::Vector3d placed = f.annotations()->frame(0).jointsXyzMm->row(joint).transpose();
    const double missMm = (placed - truth.row(joint).transpose()).norm();
    qInfo() << "placed" << missMm << "mm from the truth";
    QVERIFY2(missMm < 6, qPrintable(QString("placed %1 mm from the truth").arg(missMm)));
    QCOMPARE(f.document.pickedView(), -1);  // the clicks picked points, not views
  }

  // Placing a joint on a frame without corrected joints starts them from the fused estimate: one edit for
  // the user, so one undo step should take the frame back to no correction.
  void placingTheFirstJointIsOneUndoStep() {
    Fixture f;
    QVERIFY(setUp(f));
    const Eigen::MatrixX3d truth = *f.document.groundTruth();
    const hv::ViewGeometry geometry = *f.gallery.geometry();
    f.panel.selectJoint(2);
    f.panel.setPlacing(true);
    for (int view : {8, 16}) {
      const Eigen::Vector3d uvd = geometry.originalXyzToCrop(view, truth.row(2).transpose());
      QTest::mouseClick(&f.gallery, Qt::LeftButton, {}, f.gallery.widgetPosition(view, uvd.head<2>()).toPoint());
    }
    QVERIFY(f.annotations()->frame(0).jointsXyzMm);
    QVERIFY((f.annotations()->frame(0).jointsXyzMm->row(2) - truth.row(2)).norm() < 6);
    QCOMPARE(f.annotations()->undoStack()->count(), 1);
    f.annotations()->undoStack()->undo();
    QVERIFY(!f.annotations()->frame(0).jointsXyzMm);
  }

  // The large view of a double-click corrects as the gallery does: dragging a corrected joint there moves
  // it in the document, in that view, at its depth there, as one undo step.
  void dragInTheLargeViewMovesTheJoint() {
    Fixture f;
    QVERIFY(setUp(f));
    QVERIFY(f.tool.start("truth"));
    const Eigen::MatrixX3d truth = *f.document.groundTruth();
    const hv::ViewGeometry geometry = *f.gallery.geometry();
    const int view = 13, joint = 12;
    QTest::mouseDClick(&f.gallery, Qt::LeftButton, {}, f.gallery.cellLayout(view).image.center());
    QTRY_VERIFY(f.gallery.inspector() && f.gallery.inspector()->isVisible());
    hv::widgets::ViewInspector& inspector = *f.gallery.inspector();
    QVERIFY(QTest::qWaitForWindowExposed(&inspector));
    QCOMPARE(inspector.view(), view);
    const Eigen::Vector3d before = geometry.originalXyzToCrop(view, truth.row(joint).transpose());
    const QPoint from = inspector.widgetPosition(before.head<2>()).toPoint(), to = from + QPoint(30, -20);
    QTest::mousePress(&inspector, Qt::LeftButton, {}, from);
    QTest::mouseMove(&inspector, from + QPoint(10, -7));
    QTest::mouseMove(&inspector, to);
    QTest::mouseRelease(&inspector, Qt::LeftButton, {}, to);
    const Eigen::MatrixX3d& moved = *f.annotations()->frame(0).jointsXyzMm;
    const Eigen::Vector3d after = geometry.originalXyzToCrop(view, moved.row(joint).transpose());
    QVERIFY2((after.head<2>() - *inspector.cropPosition(to)).norm() < 1e-6,
             qPrintable(QString("joint at (%1, %2)").arg(after.x()).arg(after.y())));
    QVERIFY((after.head<2>() - before.head<2>()).norm() > 5);
    QVERIFY(std::abs(after.z() - before.z()) < 1e-9);
    for (int j = 0; j < 21; ++j) {
      if (j != joint) QVERIFY(moved.row(j) == truth.row(j));
    }
    QCOMPARE(f.annotations()->undoStack()->count(), 2);
    QCOMPARE(f.panel.selectedJoint(), joint);
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  JointCorrectionToolTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "JointCorrectionToolTest.moc"
