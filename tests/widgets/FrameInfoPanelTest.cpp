// FrameInfoPanel on a real document and scene: the frame's name, size and camera, the scene's point
// count, and where the analysis found the hand.
#include "WidgetTestData.h"
#include "hv/core/HandLocator.h"
#include "hv/core/JointLayout.h"
#include "hv/widgets/FrameInfoPanel.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <QApplication>
#include <QTest>

using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;

class FrameInfoPanelTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  void describesTheFrameAndTheHand() {
    StudioDocument document;
    hv::widgets::SceneView scene(&document);  // connected first, as in the studio
    hv::widgets::FrameInfoPanel info(&document, &scene);
    QCOMPARE(info.text(), QString("No recording open."));
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "info", 3)));
    const hv::DepthFrame& frame = document.frame();
    QString text = info.text();
    QVERIFY2(text.contains(QString::fromStdString(document.recording()->name())), qPrintable(text));
    QVERIFY(text.contains("frame 1 of 3"));
    // One frame number, counted from 1: the recording's own 0-based frame name is not shown beside it.
    QVERIFY2(QString::fromStdString(frame.name).contains("frame 0"), frame.name.c_str());
    QVERIFY2(!text.contains("frame 0"), qPrintable(text));
    QVERIFY(text.contains(QString("%1 \u00d7 %2 pixels").arg(frame.width()).arg(frame.height())));
    QVERIFY(text.contains(QString("camera fx %1, fy %2").arg(frame.intrinsics.fx).arg(frame.intrinsics.fy)));
    QVERIFY(scene.pointCount() > 0);
    QVERIFY2(text.contains(QString("%1 points").arg(scene.pointCount())), qPrintable(text));
    QVERIFY(text.contains("locating the hand"));
    QVERIFY(t::waitForAnalysis(document, 0));
    QTRY_VERIFY(info.text().contains("hand at"));
    const hv::HandCrop& crop = document.currentAnalysis()->crop;
    QVERIFY2(info.text().contains(QString("hand at u %1, v %2, %3 mm")
                                      .arg(crop.centreUvd.x(), 0, 'f', 1)
                                      .arg(crop.centreUvd.y(), 0, 'f', 1)
                                      .arg(crop.centreUvd.z(), 0, 'f', 0)),
             qPrintable(info.text()));
    document.goToFrame(2);
    QVERIFY(info.text().contains("frame 3 of 3"));
    QVERIFY(info.text().contains(QString("%1 points").arg(scene.pointCount())));
  }

  // Which locator placed the crop: the ground truth where the frame has it; the automatic locator when
  // chosen (from depth alone: the tiny model has no learned refinement), with its distance from the
  // ground truth's centre.
  void saysWhichLocatorPlacedTheCrop() {
    StudioDocument document;
    hv::widgets::SceneView scene(&document);
    hv::widgets::FrameInfoPanel info(&document, &scene);
    QVERIFY(info.centreBy().isEmpty());
    QVERIFY(t::openOnTinyModel(document, dir_, t::synthRecording(dir_, "info-locator", 2)));
    QVERIFY(t::waitForAnalysis(document, 0));
    QCOMPARE(info.centreBy(), QString("gt"));
    QTRY_VERIFY2(info.text().contains("crop centred on the ground truth"), qPrintable(info.text()));
    QVERIFY(!info.text().contains("mm from the ground truth"));
    document.setLocator("auto");
    QCOMPARE(info.centreBy(), QString("depth"));
    QVERIFY(t::waitForAnalysis(document, 0));
    QTRY_VERIFY2(info.text().contains("crop centred automatically (from depth)"), qPrintable(info.text()));
    const hv::DepthFrame& frame = document.frame();
    const Eigen::Vector3d truth = hv::HandLocator::fromGroundTruth(frame, hv::JointLayout::byName(frame.layoutName));
    const double offMm =
        (frame.intrinsics.uvdToXyz(document.currentAnalysis()->crop.centreUvd) - frame.intrinsics.uvdToXyz(truth))
            .norm();
    QVERIFY2(info.text().contains(QString("%1 mm from the ground truth's centre").arg(offMm, 0, 'f', 1)),
             qPrintable(info.text()));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  FrameInfoPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "FrameInfoPanelTest.moc"
