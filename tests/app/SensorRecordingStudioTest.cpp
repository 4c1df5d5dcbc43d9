// The studio on sensor recordings: a RealSense .bag and an Azure Kinect .mkv dropped on the window open,
// their frames show with the recorded camera, and the automatic locator (they have no labels) puts the
// crop on the hand. The files are written with librosbag and libavformat from synthetic hands, whose true
// joints say where the hand is.
#include "../io/AzureKinectTestFile.h"
#include "../io/RealSenseBagTestFile.h"
#include "MainWindow.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/widgets/StudioDocument.h"

#include <QApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <cmath>

class SensorRecordingStudioTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  const hv::SyntheticRecording hands_{hv::SyntheticRecordingOptions{}};

  void drop(hv::studio::MainWindow& window, const QString& path) {
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent dropped(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &dropped);
  }

  // Opens `path` by dropping it, then checks the camera and that frame 0's crop is on the hand (the mean of
  // its true joints).
  void dropAndFindTheHand(const QString& path, const hv::CameraIntrinsics& camera) {
    hv::studio::MainWindow window;
    window.setBatchMode(true);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    drop(window, path);
    hv::widgets::StudioDocument* document = window.document();
    QVERIFY(document->isOpen());
    QCOMPARE(document->frameCount(), 2);
    QCOMPARE(document->frame().intrinsics.width, camera.width);
    QVERIFY(std::abs(document->frame().intrinsics.fx - camera.fx) < 1e-6);
    QVERIFY(!document->groundTruth().has_value());
    QTRY_VERIFY_WITH_TIMEOUT(document->currentAnalysis() != nullptr, 180000);
    const Eigen::Vector3d truth = hands_.frame(0).groundTruthXyzMm->colwise().mean().transpose();
    const Eigen::Vector3d centre = document->currentAnalysis()->crop.centreXyzMm;
    std::printf("%s: the automatic crop centre is %.1f mm from the hand's joints' centre\n",
                qPrintable(QFileInfo(path).fileName()), (centre - truth).norm());
    QVERIFY((centre - truth).norm() < 60);
  }

 private slots:
  void aDroppedRealSenseBagOpensAndTheHandIsFound() {
    hv::test::RealSenseBagTestFile bag;
    bag.camera = hands_.camera();
    const QString path = dir_.filePath("hand.bag");
    bag.write(path.toStdString(), 2, [&](int i) {
      const hv::DepthFrame f = hands_.frame(i);
      std::vector<std::uint16_t> mm(f.depthMm.size());
      for (size_t k = 0; k < mm.size(); ++k) mm[k] = static_cast<std::uint16_t>(std::lround(f.depthMm[k]));
      return mm;
    });
    dropAndFindTheHand(path, hands_.camera());
  }

  // The synthetic 640 x 480 frame in the middle of NFOV_UNBINNED's 640 x 576, with a lens of the same
  // focal length and no distortion: the hand's joints hold in this camera too.
  void aDroppedAzureKinectRecordingOpensAndTheHandIsFound() {
    const hv::CameraIntrinsics synthetic = hands_.camera();
    hv::test::AzureKinectLens lens;
    lens.fx = synthetic.fx / 1024, lens.fy = synthetic.fy / 1024;
    lens.cx = (synthetic.u0 + 192 + 0.5) / 1024, lens.cy = (synthetic.v0 + 48 + 180 + 0.5) / 1024;
    hv::test::AzureKinectTestFile kinect;
    kinect.calibrationJson = hv::test::azureKinectCalibrationJson(lens);
    const QString path = dir_.filePath("hand.mkv");
    kinect.write(path.toStdString(), 2, [&](int i) {
      const hv::DepthFrame f = hands_.frame(i);
      std::vector<std::uint16_t> mm(640 * 576, 0);
      for (int v = 0; v < f.height(); ++v)
        for (int u = 0; u < f.width(); ++u)
          mm[static_cast<size_t>(v + 48) * 640 + u] = static_cast<std::uint16_t>(std::lround(f.at(u, v)));
      return mm;
    });
    hv::CameraIntrinsics camera = synthetic;
    camera.height = 576;
    dropAndFindTheHand(path, camera);
  }
};

QTEST_MAIN(SensorRecordingStudioTest)
#include "SensorRecordingStudioTest.moc"
