// SceneView on a real document: the frame's point cloud, the 25 rig cameras in their confidence colours
// (and the compare-mode colours), picking a camera with a click, looking through a virtual camera, and
// the skeletons shown and hidden, all checked on the rendered pixels.
#include "WidgetTestData.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/core/TeacherStudentComparison.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/widgets/VtkViewWidget.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/StudioDocument.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QSignalSpy>
#include <QTest>

using hv::widgets::SceneView;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;
using Skeleton = SceneView::Skeleton;

class SceneViewTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  int recordings_ = 0;
  const QColor kBackground{31, 33, 38}, kMagenta{255, 80, 220};

  struct Fixture {
    StudioDocument document;
    SceneView scene{&document};
  };
  // A shown 640x480 scene of frame 0 of its own recording; with `analysed`, once the analysis is there.
  bool setUp(Fixture& f, bool analysed = true) {
    f.scene.resize(640, 480);
    f.scene.show();
    if (!QTest::qWaitForWindowExposed(&f.scene)) return false;
    if (!t::openOnTinyModel(f.document, dir_, t::synthRecording(dir_, QString("scene-%1").arg(++recordings_), 2)))
      return false;
    hv::SelectionOptions options;
    options.selector = hv::Selector::Teacher;
    options.views = 3;
    f.document.setSelectionOptions(options);
    return !analysed || t::waitForAnalysis(f.document, 0);
  }
  static void hideSkeletons(SceneView& scene) {
    for (Skeleton s : {Skeleton::Truth, Skeleton::Fused, Skeleton::Picked, Skeleton::Corrected})
      scene.setSkeletonVisible(s, false);
  }
  // From behind the original camera, on the line through the hand centre: every rig camera lies between
  // the eye and the hand, none hiding another.
  static void lookFromBehind(Fixture& f) {
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    const Eigen::Vector3d eye = -3 * c;
    vtkCamera* camera = f.scene.renderer()->GetActiveCamera();
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(c.data());
    camera->SetViewUp(0, -1, 0);
    camera->SetViewAngle(35);
    f.scene.renderer()->ResetCameraClippingRange();
  }
  // Image pixel (device pixels, y down) where world point `p` lands, and whether it is in front of the eye.
  static std::optional<QPoint> project(SceneView& scene, const Eigen::Vector3d& p, const QImage& image) {
    scene.renderer()->SetWorldPoint(p.x(), p.y(), p.z(), 1);
    scene.renderer()->WorldToDisplay();
    const double* d = scene.renderer()->GetDisplayPoint();
    if (d[2] < 0 || d[2] > 1) return std::nullopt;
    const QPoint at(int(std::lround(d[0])), image.height() - 1 - int(std::lround(d[1])));
    return image.rect().contains(at) ? std::optional(at) : std::nullopt;
  }
  // What the scene draws for view `v`'s camera: the pixel of a point inside its frustum, halfway from its
  // apex along its axis (inside the pyramid, so inside its silhouette from any side).
  static QColor cameraColour(Fixture& f, int v, const QImage& image) {
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    const Eigen::Vector3d inside =
        hv::CameraRigLayer::cameraCentre(rig, v, c) + 0.5 * 0.07 * c.norm() * rig.rotation(v).transpose().col(2);
    const std::optional<QPoint> at = project(f.scene, inside, image);
    return at ? image.pixelColor(*at) : QColor();
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("HandViewTests");
    QVERIFY(dir_.isValid());
    t::isolateSettings(dir_);
  }

  // The frame's measured pixels become the cloud (one point each), drawn in many depth colours; the rig
  // and the cube wait for the analysis (no camera to point at before it).
  void showsTheFramesPointCloud() {
    Fixture f;
    const QImage empty = f.scene.grabImage();
    QVERIFY(setUp(f, false));
    const hv::DepthFrame& frame = f.document.frame();
    int measured = 0;
    for (float d : frame.depthMm) measured += d >= 1 && d <= 10000;
    QVERIFY(measured > 100);
    QCOMPARE(f.scene.pointCount(), measured);
    const QImage image = f.scene.grabImage();
    QVERIFY2(t::distinctColours(image) > t::distinctColours(empty) + 20, "the scene shows no point cloud");
    QCOMPARE(f.scene.cameraAt(QPoint(320, 240)), -1);
  }

  // From behind, each camera's frustum shows its colour: the kept views (teacher's top 3) brighter than
  // every other, and within each group a more confident view never dimmer than a less confident one.
  void camerasShowTheirConfidence() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    lookFromBehind(f);
    const QImage image = f.scene.grabImage();
    const std::vector<double> confidence =
        StudioDocument::confidences(*f.document.currentAnalysis(), f.document.selectionOptions());
    const std::vector<int> kept = f.document.currentEstimate()->views;
    std::vector<QColor> colour(25);
    for (int v = 0; v < 25; ++v) {
      colour[size_t(v)] = cameraColour(f, v, image);
      QVERIFY2(colour[size_t(v)].isValid(), qPrintable(QString("camera %1 is out of the picture").arg(v)));
      QVERIFY2(!t::near(colour[size_t(v)], kBackground, 6), qPrintable(QString("camera %1 is not drawn").arg(v)));
    }
    auto isKept = [&](int v) { return std::count(kept.begin(), kept.end(), v) > 0; };
    auto brightness = [&](int v) {
      return colour[size_t(v)].red() + colour[size_t(v)].green() + colour[size_t(v)].blue();
    };
    for (int a = 0; a < 25; ++a) {
      for (int b = 0; b < 25; ++b) {
        if (isKept(a) && !isKept(b)) {
          QVERIFY2(brightness(a) > brightness(b),
                   qPrintable(QString("kept camera %1 is not brighter than camera %2").arg(a).arg(b)));
        }
        if (isKept(a) == isKept(b) && confidence[size_t(a)] > confidence[size_t(b)]) {
          QVERIFY2(colour[size_t(a)].red() >= colour[size_t(b)].red() - 3,
                   qPrintable(QString("camera %1 (%2) is dimmer than camera %3 (%4)")
                                  .arg(a)
                                  .arg(confidence[size_t(a)])
                                  .arg(b)
                                  .arg(confidence[size_t(b)])));
        }
      }
    }
    // In compare mode the colours say who picks a camera: both white, the teacher alone cyan, the student
    // alone orange (as the selection panel's tooltip tells).
    f.document.setCompareMode(true);
    const QImage compared = f.scene.grabImage();
    const auto comparison =
        hv::TeacherStudentComparison::of(*f.document.currentAnalysis(), f.document.selectionOptions());
    QVERIFY(comparison);
    const std::vector<int>& byTeacher = comparison->teacher.views;
    const std::vector<int>& byStudent = comparison->student.views;
    int both = 0;
    for (int v = 0; v < 25; ++v) {
      const bool teacher = std::count(byTeacher.begin(), byTeacher.end(), v) > 0;
      const bool student = std::count(byStudent.begin(), byStudent.end(), v) > 0;
      const QColor c = cameraColour(f, v, compared);
      if (teacher && student) {
        ++both;
        QVERIFY2(t::near(c, Qt::white), qPrintable(QString("camera %1 both pick").arg(v)));
      } else if (teacher) {
        QVERIFY2(c.blue() > c.red() + 100 && c.green() > 150, qPrintable(QString("camera %1: the teacher's").arg(v)));
      } else if (student) {
        QVERIFY2(c.red() > c.blue() + 100, qPrintable(QString("camera %1: the student's").arg(v)));
      } else {
        QVERIFY2(c.red() + c.green() + c.blue() < 3 * 150,
                 qPrintable(QString("camera %1 is picked by neither").arg(v)));
      }
    }
    qInfo() << "cameras both networks pick:" << both;
  }

  // cameraAt finds the camera drawn under a point; a click there picks its view in the document, a drag
  // from there does not, and a click on empty space picks nothing.
  void clickOnACameraPicksItsView() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    lookFromBehind(f);
    const QImage image = f.scene.grabImage();
    const double ratio = f.scene.devicePixelRatioF();
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    auto widgetPoint = [&](int v) {
      const QPoint p = *project(f.scene, hv::CameraRigLayer::cameraCentre(rig, v, c), image);
      return QPoint(int(p.x() / ratio), int(p.y() / ratio));
    };
    for (int v = 0; v < 25; ++v) QCOMPARE(f.scene.cameraAt(widgetPoint(v)), v);
    QCOMPARE(f.scene.cameraAt(QPoint(3, 3)), -1);
    QSignalSpy changed(&f.document, &StudioDocument::selectionChanged);
    QTest::mouseClick(&f.scene, Qt::LeftButton, {}, widgetPoint(4));
    QCOMPARE(f.document.pickedView(), 4);
    QTest::mouseClick(&f.scene, Qt::LeftButton, {}, QPoint(3, 3));
    QCOMPARE(f.document.pickedView(), 4);
    QCOMPARE(changed.count(), 1);
    lookFromBehind(f);
    const QPoint from = widgetPoint(20);
    QTest::mousePress(&f.scene, Qt::LeftButton, {}, from);
    QTest::mouseRelease(&f.scene, Qt::LeftButton, {}, from + QPoint(30, 0));
    QCOMPARE(f.document.pickedView(), 4);
  }

  // Looking through virtual camera v puts the eye at that camera, aimed at the hand centre (the hand is in
  // the middle of the picture) and says so; before the analysis there is no camera to look through.
  void looksThroughAVirtualCamera() {
    Fixture f;
    QVERIFY(setUp(f, false));
    QSignalSpy message(&f.scene, &SceneView::message);
    double before[3];
    f.scene.renderer()->GetActiveCamera()->GetPosition(before);
    f.scene.lookThroughVirtualCamera(6);  // the analysis is delivered by the event loop: not yet here
    QCOMPARE(message.count(), 0);
    double unchanged[3];
    f.scene.renderer()->GetActiveCamera()->GetPosition(unchanged);
    QCOMPARE(Eigen::Vector3d(unchanged[0], unchanged[1], unchanged[2]),
             Eigen::Vector3d(before[0], before[1], before[2]));
    QVERIFY(t::waitForAnalysis(f.document, 0));
    hideSkeletons(f.scene);
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    for (int v : {6, hv::VirtualCameraRig::kOriginalView, 18}) {
      f.scene.lookThroughVirtualCamera(v);
      QVERIFY(message.last().first().toString().contains(
          v == hv::VirtualCameraRig::kOriginalView ? QString("original camera") : QString("virtual camera %1").arg(v)));
      double position[3], focal[3];
      f.scene.renderer()->GetActiveCamera()->GetPosition(position);
      f.scene.renderer()->GetActiveCamera()->GetFocalPoint(focal);
      QVERIFY((Eigen::Vector3d(position[0], position[1], position[2]) - hv::CameraRigLayer::cameraCentre(rig, v, c))
                  .norm() < 1e-6);
      QVERIFY((Eigen::Vector3d(focal[0], focal[1], focal[2]) - c).norm() < 1e-6);
      const QImage image = f.scene.grabImage();
      const QPoint middle(image.width() / 2, image.height() / 2);
      int hand = 0;
      for (int dy = -6; dy <= 6; dy += 2) {
        for (int dx = -6; dx <= 6; dx += 2) hand += !t::near(image.pixelColor(middle + QPoint(dx, dy)), kBackground, 6);
      }
      // The middle is the hand centre, inside the hand: seen from the side the surface around it may be thin.
      QVERIFY2(hand >= 10,
               qPrintable(QString("view %1: the hand is not in the middle (%2 of 49 samples)").arg(v).arg(hand)));
    }
    QCOMPARE(message.count(), 3);
  }

  // The corrected joints are drawn magenta over the cloud where they are; each skeleton can be hidden,
  // and a hidden one leaves no trace in the picture.
  void skeletonsShowAndHide() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    const QImage none = f.scene.grabImage();
    QCOMPARE(t::countColour(none, kMagenta), 0);
    hv::FrameAnnotation a = f.document.annotations()->frame(0);
    a.jointsXyzMm = *f.document.groundTruth();
    a.visible.assign(21, true);
    f.document.annotations()->change(0, a, "correct");
    f.scene.setSkeletonVisible(Skeleton::Corrected, true);
    const QImage corrected = f.scene.grabImage();
    int drawn = 0, inView = 0;
    for (int j = 0; j < 21; ++j) {
      const std::optional<QPoint> at = project(f.scene, a.jointsXyzMm->row(j).transpose(), corrected);
      if (!at) continue;
      ++inView;
      drawn += t::countColour(corrected, kMagenta, QRect(*at - QPoint(2, 2), QSize(5, 5))) > 0;
    }
    QVERIFY(inView >= 15);
    QVERIFY2(drawn >= inView - 1,
             qPrintable(QString("%1 of %2 corrected joints drawn magenta").arg(drawn).arg(inView)));
    f.scene.setSkeletonVisible(Skeleton::Corrected, false);
    QCOMPARE(f.scene.grabImage(), none);
    auto differing = [](const QImage& x, const QImage& y) {
      int n = 0;
      for (int yy = 0; yy < x.height(); ++yy) {
        for (int xx = 0; xx < x.width(); ++xx) n += x.pixel(xx, yy) != y.pixel(xx, yy);
      }
      return n;
    };
    // Random weights may put the fused joints close together: the joints' dots alone still show.
    for (Skeleton s : {Skeleton::Truth, Skeleton::Fused}) {
      f.scene.setSkeletonVisible(s, true);
      const int changed = differing(f.scene.grabImage(), none);
      qInfo() << "skeleton" << int(s) << "changes" << changed << "pixels";
      QVERIFY2(changed > 30, qPrintable(QString("skeleton %1 is not drawn").arg(int(s))));
      f.scene.setSkeletonVisible(s, false);
      QCOMPARE(f.scene.grabImage(), none);
    }
    // The picked view's skeleton appears once a view is picked.
    f.scene.setSkeletonVisible(Skeleton::Picked, true);
    QCOMPARE(f.scene.grabImage(), none);
    f.document.setPickedView(3);
    QVERIFY2(differing(f.scene.grabImage(), none) > 30, "the picked view's skeleton is not drawn");
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  SceneViewTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "SceneViewTest.moc"
