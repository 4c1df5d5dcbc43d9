// SceneView on a real document: the frame's point cloud with the crop cube's points standing out, the 25
// rig cameras on their sphere cap in their confidence colours (and the compare-mode colours) with the
// selected ones labelled, the default view and the camera kept across frames, named viewpoints, picking a
// camera with a click, looking through a virtual camera, the skeletons in their styles, the legend in the
// exported image and the teaching stages, all checked on the rendered pixels.
#include "WidgetTestData.h"
#include "hv/core/Pipeline.h"
#include "hv/core/TeacherStudentComparison.h"
#include "hv/core/VirtualCameraRig.h"
#include "hv/io/FrameResultsFile.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/ConfidenceColorMap.h"
#include "hv/widgets/PipelineStrip.h"
#include "hv/widgets/SceneView.h"
#include "hv/widgets/SkeletonStyle.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/VtkViewWidget.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QFontInfo>
#include <QSignalSpy>
#include <QTest>
#include <map>

using hv::widgets::SceneView;
using hv::widgets::StudioDocument;
namespace t = hv::widgets::test;
using Skeleton = SceneView::Skeleton;

class SceneViewTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  int recordings_ = 0;
  const QColor kBackground{31, 33, 38}, kMagenta{255, 60, 200};

  struct Fixture {
    StudioDocument document;
    SceneView scene{&document};
  };
  // A shown 640x480 scene of frame 0 of its own recording; with `analysed`, once the analysis is there.
  bool setUp(Fixture& f, bool analysed = true, QSize size = {640, 480}) {
    f.scene.setCameraAnimationMs(0);
    f.scene.resize(size);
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
  static double luma(const QColor& c) { return 0.2126 * c.red() + 0.7152 * c.green() + 0.0722 * c.blue(); }
  struct Pose {
    Eigen::Vector3d position, focal, up;
  };
  static Pose pose(SceneView& scene) {
    Pose p;
    vtkCamera* camera = scene.renderer()->GetActiveCamera();
    camera->GetPosition(p.position.data());
    camera->GetFocalPoint(p.focal.data());
    camera->GetViewUp(p.up.data());
    return p;
  }
  static bool same(const Pose& a, const Pose& b, double tolerance = 1e-6) {
    return (a.position - b.position).norm() < tolerance && (a.focal - b.focal).norm() < tolerance &&
           (a.up - b.up).norm() < tolerance;
  }
  static void hideSkeletons(SceneView& scene) {
    for (Skeleton s : {Skeleton::Truth, Skeleton::Fused, Skeleton::Picked, Skeleton::Corrected, Skeleton::SecondRun})
      scene.setSkeletonVisible(s, false);
  }
  // A second run of the open recording, as `handview analyze --full` writes it, by other weights.
  static QString writeSecondRun(const StudioDocument& document, const QString& path) {
    hv::ModelBundleInfo info;
    info.name = "widget-test-second";
    info.jointLayout = "handview21";
    info.backbone = "resnet18-tiny";
    const hv::Pipeline pipeline(hv::ModelBundle::createRandom(info, 11));
    hv::RecordingAnalyzerOptions options;
    options.fullAnalysis = true;
    hv::RecordingAnalyzer analyzer(pipeline, *document.recording(), options);
    hv::FrameResults results = analyzer.header();
    for (int i = 0; i < document.frameCount(); ++i) results.frames.push_back(analyzer.analyze(i));
    hv::FrameResults::writeJson(path.toStdString(), results);
    return path;
  }
  // Frame 0's joints corrected, every one 4 mm off the ground truth on each axis: the corrected skeleton.
  static Eigen::MatrixX3d correctEveryJoint(Fixture& f) {
    hv::FrameAnnotation corrected = f.document.annotations()->frame(0);
    corrected.jointsXyzMm = *f.document.groundTruth() + Eigen::MatrixX3d::Constant(21, 3, 4.0);
    corrected.visible.assign(21, true);
    f.document.annotations()->change(0, corrected, "correct");
    return *corrected.jointsXyzMm;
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
  // What the scene draws for view `v`'s camera: the pixel of a point inside its frustum, most of the way
  // from its apex along its axis and towards the bottom of its image (inside the pyramid, so inside its
  // silhouette from any side; below the apex, away from the label over a selected camera).
  static QColor cameraColour(Fixture& f, int v, const QImage& image) {
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    const Eigen::Matrix3d axes = rig.rotation(v).transpose();
    const Eigen::Vector3d inside = hv::CameraRigLayer::cameraCentre(rig, v, c) +
                                   hv::CameraRigLayer::glyphSizeMm(c) * (0.85 * axes.col(2) + 0.3 * axes.col(1));
    const std::optional<QPoint> at = project(f.scene, inside, image);
    if (!at) return QColor();
    // The commonest colour around it: a frustum's outline or a guide line may cross the very pixel.
    std::map<QRgb, int> counts;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const QPoint q = *at + QPoint(dx, dy);
        if (image.rect().contains(q)) ++counts[image.pixel(q)];
      }
    }
    return QColor(
        std::max_element(counts.begin(), counts.end(), [](auto& x, auto& y) { return x.second < y.second; })->first);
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
    f.scene.setCameraLabelsVisible(false);  // from behind, a label may cover a neighbouring camera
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
    auto brightness = [&](int v) { return luma(colour[size_t(v)]); };
    for (int a = 0; a < 25; ++a) {
      for (int b = 0; b < 25; ++b) {
        if (isKept(a) && !isKept(b)) {
          QVERIFY2(brightness(a) > brightness(b),
                   qPrintable(QString("kept camera %1 (%3) is not brighter than camera %2 (%4)")
                                  .arg(a)
                                  .arg(b)
                                  .arg(colour[size_t(a)].name())
                                  .arg(colour[size_t(b)].name())));
        }
        // The map is viridis: its lightness, not any one channel, rises with the value.
        if (isKept(a) == isKept(b) && confidence[size_t(a)] > confidence[size_t(b)]) {
          QVERIFY2(luma(colour[size_t(a)]) >= luma(colour[size_t(b)]) - 2,
                   qPrintable(QString("camera %1 (%2, %5) is dimmer than camera %3 (%4, %6)")
                                  .arg(a)
                                  .arg(confidence[size_t(a)])
                                  .arg(b)
                                  .arg(confidence[size_t(b)])
                                  .arg(colour[size_t(a)].name())
                                  .arg(colour[size_t(b)].name())));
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
      // The camera looked through has no frustum: from its apex the eye would see only its faces.
      QCOMPARE(f.scene.rigLayer()->actor()->GetMapper()->GetInput()->GetNumberOfCells(), vtkIdType(24 * 4));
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
    QTest::mouseClick(&f.scene, Qt::LeftButton, {}, QPoint(3, 3));  // the user's hand: every frustum back
    QCOMPARE(f.scene.rigLayer()->actor()->GetMapper()->GetInput()->GetNumberOfCells(), vtkIdType(25 * 4));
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
    // Pixels that differ outside the legend (which lists the skeletons shown).
    auto differing = [&f](const QImage& x, const QImage& y) {
      const QRect legend = f.scene.legendRect().adjusted(-2, -2, 2, 2);
      int n = 0;
      for (int yy = 0; yy < x.height(); ++yy) {
        for (int xx = 0; xx < x.width(); ++xx) n += x.pixel(xx, yy) != y.pixel(xx, yy) && !legend.contains(xx, yy);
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

  // The default view: all 25 cameras and the hand's cube in the picture, none under the legend, from an
  // oblique direction (neither the original camera's axis nor any rig camera's).
  void defaultViewFramesTheRigAndTheHand() {
    for (QSize size : {QSize(640, 480), QSize(480, 640), QSize(490, 690)}) {  // the last: the studio's
      Fixture f;
      QVERIFY(setUp(f, true, size));
      const QImage image = f.scene.grabImage();
      const hv::FrameAnalysis& a = *f.document.currentAnalysis();
      const Eigen::Vector3d c = a.crop.centreXyzMm;
      const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
      const QRect legend = f.scene.legendRect();
      QVERIFY2(!legend.isEmpty(), "no legend");
      for (int v = 0; v < 25; ++v) {
        const std::optional<QPoint> at = project(f.scene, hv::CameraRigLayer::cameraCentre(rig, v, c), image);
        QVERIFY2(
            at,
            qPrintable(QString("camera %1 is outside the %2x%3 picture").arg(v).arg(size.width()).arg(size.height())));
        QVERIFY2(!legend.contains(*at), qPrintable(QString("camera %1 is under the legend").arg(v)));
        // The whole glyph, its rim too (the 1280x800 studio cut the lowest camera's).
        for (const Eigen::Vector3d& corner :
             hv::CameraRigLayer::frustumCorners(rig, v, c, hv::CameraRigLayer::glyphSizeMm(c))) {
          QVERIFY2(
              project(f.scene, corner, image),
              qPrintable(
                  QString("camera %1's rim is outside the %2x%3 picture").arg(v).arg(size.width()).arg(size.height())));
        }
      }
      QVERIFY(project(f.scene, c, image));
      // Oblique: off the original camera's axis, neither from the side nor from above.
      const Pose p = pose(f.scene);
      const Eigen::Vector3d direction = (p.position - p.focal).normalized();
      QVERIFY(std::abs(direction.dot(-c.normalized())) < 0.9);
      QVERIFY(std::abs(direction.x()) > 0.2 && std::abs(direction.y()) > 0.2 && std::abs(direction.z()) > 0.2);
    }
  }

  // A recording whose frame is in the analysis cache has its analysis the moment it opens, before the
  // scene is shown at its size: the first picture is still the rig overview framed for the shown shape
  // (every camera in it, none under the legend, the view `r` gives), a resize frames it again, and once
  // the user moves the camera a resize leaves it where it is.
  void overviewFromTheCacheIsFramedForTheShownSize() {
    const QString recording = t::synthRecording(dir_, "scene-cached", 2);
    {
      StudioDocument document;
      QVERIFY(t::openOnTinyModel(document, dir_, recording));
      QVERIFY(t::waitForAnalysis(document, 0));
      document.writeCacheNow();
    }
    Fixture f;
    f.scene.setCameraAnimationMs(0);
    f.scene.resize(900, 240);  // not the shape it is shown in
    QVERIFY(t::openOnTinyModel(f.document, dir_, recording));
    QVERIFY2(f.document.currentAnalysis(), "the frame's analysis did not come from the cache");
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    auto framesTheRig = [&](const QString& when) {
      const QImage image = f.scene.grabImage();
      const QRect legend = f.scene.legendRect();
      for (int v = 0; v < 25; ++v) {
        const std::optional<QPoint> at =
            project(f.scene, hv::CameraRigLayer::cameraCentre(rig, v, a.crop.centreXyzMm), image);
        if (!at || legend.contains(*at))
          return QString("%1: camera %2 is %3").arg(when).arg(v).arg(at ? "under the legend" : "outside the picture");
      }
      const Pose shown = pose(f.scene);
      QTest::keyClick(&f.scene, Qt::Key_R);
      return same(pose(f.scene), shown, 1e-6) ? QString() : when + ": not the view `r` gives";
    };
    f.scene.resize(480, 640);
    f.scene.show();
    QVERIFY(QTest::qWaitForWindowExposed(&f.scene));
    QString problem = framesTheRig("first shown");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    f.scene.resize(820, 360);
    QTRY_COMPARE(f.scene.grabImage().size(), QSize(820, 360) * f.scene.devicePixelRatioF());
    problem = framesTheRig("resized");
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    // The user's camera (a drag) is theirs through a resize.
    const Pose automatic = pose(f.scene);
    QTest::mousePress(&f.scene, Qt::LeftButton, {}, QPoint(300, 180));
    QTest::mouseMove(&f.scene, QPoint(360, 200));
    QTest::mouseRelease(&f.scene, Qt::LeftButton, {}, QPoint(360, 200));
    const Pose mine = pose(f.scene);
    QVERIFY2(!same(mine, automatic, 1), "the drag did not turn the camera");
    f.scene.resize(640, 480);
    QTRY_COMPARE(f.scene.grabImage().size(), QSize(640, 480) * f.scene.devicePixelRatioF());
    QVERIFY2(same(pose(f.scene), mine), "a resize moved the user's camera");
  }

  // `r` (and View > Rig Overview) gives the same view wherever the camera was.
  void resetGivesTheSameViewFromAnywhere() {
    Fixture f;
    QVERIFY(setUp(f));
    const Pose first = pose(f.scene);
    for (int k = 0; k < 3; ++k) {
      if (k == 0) lookFromBehind(f);
      if (k == 1) f.scene.lookThroughVirtualCamera(3);
      if (k == 2) f.scene.showViewpoint(SceneView::Viewpoint::Top);
      QVERIFY(!same(pose(f.scene), first, 1));
      QTest::keyClick(&f.scene, Qt::Key_R);
      QVERIFY2(same(pose(f.scene), first), qPrintable(QString("r from place %1 gives another view").arg(k)));
    }
  }

  // The user's camera stays through frame steps (and so Play and video export) and selection changes.
  void cameraSurvivesFrameStepsAndSelectionChanges() {
    Fixture f;
    QVERIFY(setUp(f));
    lookFromBehind(f);
    f.scene.renderer()->GetActiveCamera()->Azimuth(17);
    const Pose mine = pose(f.scene);
    f.document.showFrame(1);
    QVERIFY(t::waitForAnalysis(f.document, 1));
    QCoreApplication::processEvents();
    f.scene.grabImage();
    QVERIFY2(same(pose(f.scene), mine), "a frame step moved the camera");
    hv::SelectionOptions options = f.document.selectionOptions();
    options.views = 5;
    f.document.setSelectionOptions(options);
    f.document.setCompareMode(true);
    f.document.setPickedView(2);
    f.scene.grabImage();
    QVERIFY2(same(pose(f.scene), mine), "a selection change moved the camera");
    f.document.showFrame(0);
    QVERIFY(t::waitForAnalysis(f.document, 0));
    QVERIFY(same(pose(f.scene), mine));
  }

  // The sphere cap: one arc per rig row and column through the camera centres, drawn where its midpoints
  // land; a ray from every camera to the hand centre.
  void capGridAndRaysAreDrawn() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    const hv::CameraRigLayer* rig = f.scene.rigLayer();
    QCOMPARE(const_cast<vtkPolyData*>(rig->capGrid())->GetNumberOfLines(), vtkIdType(10));
    QCOMPARE(const_cast<vtkPolyData*>(rig->rays())->GetNumberOfLines(), vtkIdType(25));
    QVERIFY(rig->guidesVisible());
    const QImage image = f.scene.grabImage();
    const hv::VirtualCameraRig grid = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    auto drawnNear = [&](const Eigen::Vector3d& p) {
      const std::optional<QPoint> at = project(f.scene, p, image);
      if (!at) return false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const QPoint q = *at + QPoint(dx, dy);
          if (image.rect().contains(q) && !t::near(image.pixelColor(q), kBackground, 8)) return true;
        }
      }
      return false;
    };
    int rays = 0, arcs = 0;
    for (int v = 0; v < 25; ++v) {
      const Eigen::Vector3d camera = hv::CameraRigLayer::cameraCentre(grid, v, c);
      rays += drawnNear(camera + 0.55 * (c - camera));
      if (v % 5 < 4) {
        // Halfway along the arc to the next camera of the row: on the sphere, not on the chord.
        const Eigen::Vector3d next = hv::CameraRigLayer::cameraCentre(grid, v + 1, c);
        const Eigen::Vector3d mid = c + (c - camera).norm() * ((camera + next) / 2 - c).normalized();
        arcs += drawnNear(mid);
      }
    }
    qInfo() << "ray midpoints drawn:" << rays << "of 25, row arc midpoints drawn:" << arcs << "of 20";
    QVERIFY(rays >= 22);
    QVERIFY(arcs >= 17);
  }

  // The selected cameras carry labels (index and weight) in the scene: one per selected view, light text
  // just above each camera.
  void selectedCamerasAreLabelled() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    for (int n : {3, 5}) {
      hv::SelectionOptions options = f.document.selectionOptions();
      options.views = n;
      f.document.setSelectionOptions(options);
      std::vector<int> expected = f.document.currentEstimate()->views, labelled = f.scene.labelledViews();
      std::sort(expected.begin(), expected.end());
      std::sort(labelled.begin(), labelled.end());
      QCOMPARE(labelled, expected);
      const QImage image = f.scene.grabImage();
      const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
      const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
      const double ratio = f.scene.devicePixelRatioF();
      for (int v : expected) {
        const std::optional<QPoint> at = project(f.scene, hv::CameraRigLayer::cameraCentre(rig, v, c), image);
        QVERIFY(at);
        const QRect above = f.scene.labelRect(v);
        QVERIFY2(!above.isEmpty() && above.bottom() < at->y() && std::abs(above.center().x() - at->x()) <= 2,
                 qPrintable(QString("camera %1's label is not over it").arg(v)));
        QVERIFY(above.height() < int(30 * ratio));
        int text = 0;
        for (int y = std::max(0, above.top()); y <= std::min(image.height() - 1, above.bottom()); ++y) {
          for (int x = std::max(0, above.left()); x <= std::min(image.width() - 1, above.right()); ++x) {
            const QColor p = image.pixelColor(x, y);
            text += p.red() > 235 && p.green() > 235 && p.blue() > 235;
          }
        }
        QVERIFY2(text > 10, qPrintable(QString("no label over camera %1 (%2 light pixels)").arg(v).arg(text)));
      }
    }
    f.document.setCompareMode(true);  // both selections are marked by colour, and the labels give way
    QVERIFY(f.scene.labelledViews().empty());
  }

  // The legend and the labels grow with the widget's type (presenter mode's larger font), not only with
  // the device pixel ratio.
  void legendAndLabelsFollowTheFont() {
    Fixture f;
    QVERIFY(setUp(f, true, {900, 700}));
    f.scene.grabImage();
    const QRect legend = f.scene.legendRect();
    QVERIFY(!f.scene.labelledViews().empty());
    const int v = f.scene.labelledViews().front();
    const QRect label = f.scene.labelRect(v);
    QVERIFY(!legend.isEmpty() && !label.isEmpty());
    QFont larger = f.scene.font();
    larger.setPixelSize(2 * QFontInfo(f.scene.font()).pixelSize());
    f.scene.setFont(larger);
    f.scene.grabImage();
    QVERIFY2(f.scene.legendRect().height() > 1.6 * legend.height(),
             qPrintable(QString("legend %1 px tall, was %2").arg(f.scene.legendRect().height()).arg(legend.height())));
    QVERIFY2(f.scene.labelRect(v).height() > 1.6 * label.height(),
             qPrintable(QString("label %1 px tall, was %2").arg(f.scene.labelRect(v).height()).arg(label.height())));
  }

  // Neighbouring cameras' labels never cover one another, from any direction: a label that would rises
  // over the one below it, still over its own camera.
  void labelsNeverCoverOneAnotherNorTheLegend() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    hv::SelectionOptions options = f.document.selectionOptions();
    options.views = 10;
    f.document.setSelectionOptions(options);
    const std::vector<int> views = f.scene.labelledViews();
    QCOMPARE(int(views.size()), 10);
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    int lifted = 0;
    for (int step = 0; step < 12; ++step) {
      f.scene.renderer()->GetActiveCamera()->Azimuth(30);
      f.scene.renderer()->ResetCameraClippingRange();
      const QImage image = f.scene.grabImage();
      std::vector<QRect> rects;
      for (int v : views) {
        const std::optional<QPoint> at = project(f.scene, hv::CameraRigLayer::cameraCentre(rig, v, c), image);
        const QRect r = f.scene.labelRect(v);
        if (!at || r.isEmpty()) continue;
        // Above its camera, or pushed below the legend, which no label covers.
        const QRect legend = f.scene.legendRect();
        QVERIFY2(!r.intersects(legend), qPrintable(QString("view %1's label covers the legend").arg(v)));
        QVERIFY(std::abs(r.center().x() - at->x()) <= 2);
        QVERIFY(r.bottom() < at->y() || r.top() > legend.bottom());
        lifted += at->y() - r.bottom() > int(12 * f.scene.devicePixelRatioF());
        for (const QRect& other : rects)
          QVERIFY2(!other.intersects(r),
                   qPrintable(QString("at %1 degrees view %2's label covers another").arg(30 * (step + 1)).arg(v)));
        rects.push_back(r);
      }
      QVERIFY(rects.size() >= 5);
    }
    qInfo() << "labels lifted over a neighbour's:" << lifted;
    QVERIFY2(lifted > 0, "no two labels ever met: the test shows nothing");
  }

  // The least confident camera, not selected, still stands out from the background; the map's low end
  // does too, as does a colour of the map's every part.
  void lowestConfidenceStaysVisible() {
    const QColor background = kBackground;
    for (double v : {0.0, 0.1, 0.5, 1.0})
      QVERIFY2(luma(hv::widgets::ConfidenceColorMap::colour(v)) > luma(background) + 40,
               qPrintable(QString::number(v)));
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    lookFromBehind(f);
    const QImage image = f.scene.grabImage();
    const std::vector<double> confidence =
        StudioDocument::confidences(*f.document.currentAnalysis(), f.document.selectionOptions());
    const int lowest = int(std::min_element(confidence.begin(), confidence.end()) - confidence.begin());
    const QColor c = cameraColour(f, lowest, image);
    qInfo() << "least confident camera" << lowest << c << "luma" << luma(c) << "background" << luma(background);
    QVERIFY2(luma(c) > luma(background) + 20, "the least confident camera melts into the background");
  }

  // Points inside the crop cube keep their colours; the rest are dimmed towards the background, or hidden.
  void pointsOutsideTheCropAreDimmedOrHidden() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const hv::DepthFrame& frame = f.document.frame();
    const Eigen::Vector3d lo = a.crop.centreXyzMm - a.crop.cubeMm / 2, hi = a.crop.centreXyzMm + a.crop.cubeMm / 2;
    int inside = 0;
    std::optional<Eigen::Vector3d> outsidePoint, insidePoint;
    for (int v = 0; v < frame.height(); ++v) {
      for (int u = 0; u < frame.width(); ++u) {
        const float d = frame.at(u, v);
        if (d < 1 || d > 10000) continue;
        const Eigen::Vector3d p =
            frame.intrinsics.uvdToXyz({double(u), double(v), double(d)}).cast<float>().cast<double>();
        const bool in = (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
        inside += in;
        // The outside point farthest from the hand: its neighbours in the picture are outside too.
        const bool central = u > 60 && u < frame.width() - 60 && v > 60 && v < frame.height() - 60;
        if (!in && central &&
            (!outsidePoint || (p - a.crop.centreXyzMm).norm() > (*outsidePoint - a.crop.centreXyzMm).norm()))
          outsidePoint = p;
      }
    }
    qInfo() << "points" << f.scene.pointCount() << "inside the crop" << inside;
    QVERIFY(inside > 100);
    QCOMPARE(f.scene.drawnPointCount(), f.scene.pointCount());  // dimmed, not gone
    f.scene.lookThroughOriginalCamera();
    const QImage dimmed = f.scene.grabImage();
    f.scene.setHideOutsideCrop(true);
    QCOMPARE(f.scene.drawnPointCount(), inside);
    const QImage hidden = f.scene.grabImage();
    if (inside < f.scene.pointCount()) {
      QVERIFY(outsidePoint);
      const std::optional<QPoint> at = project(f.scene, *outsidePoint, dimmed);
      QVERIFY(at);
      const QColor d = dimmed.pixelColor(*at), h = hidden.pixelColor(*at);
      qInfo() << "an outside point: dimmed" << d << "hidden" << h;
      QVERIFY2(!t::near(d, kBackground, 3) && t::near(d, kBackground, 60), "an outside point is not dimmed");
      QVERIFY2(t::near(h, kBackground, 3), "an outside point is not hidden");
    }
    f.scene.setHideOutsideCrop(false);
    QCOMPARE(f.scene.drawnPointCount(), f.scene.pointCount());
  }

  // Each skeleton in its own style: at its joints the picture has its colour (ground truth near-white,
  // the picked view's amber, corrected magenta, the fused estimate its finger colours).
  void eachSkeletonHasItsColour() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    f.document.setPickedView(5);
    const Eigen::MatrixX3d corrected = correctEveryJoint(f);
    f.scene.lookThroughOriginalCamera();
    using hv::widgets::SkeletonRole;
    const hv::FrameAnalysis& a = *f.document.currentAnalysis();
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    const struct {
      Skeleton skeleton;
      SkeletonRole role;
      Eigen::MatrixX3d joints;
    } cases[] = {{Skeleton::Truth, SkeletonRole::Truth, *f.document.groundTruth()},
                 {Skeleton::Picked, SkeletonRole::Picked, a.views[5].xyzMm},
                 {Skeleton::Corrected, SkeletonRole::Corrected, corrected},
                 {Skeleton::Fused, SkeletonRole::Fused, f.document.currentEstimate()->xyzMm}};
    for (const auto& k : cases) {
      f.scene.setSkeletonVisible(k.skeleton, true);
      const QImage image = f.scene.grabImage();
      const hv::widgets::SkeletonStyle& style = hv::widgets::skeletonStyle(k.role);
      int inView = 0, matching = 0;
      for (int j = 0; j < 21; ++j) {
        const std::optional<QPoint> at = project(f.scene, k.joints.row(j).transpose(), image);
        if (!at) continue;
        ++inView;
        const auto rgb = style.perFinger ? hv::fingerColour(layout.jointFingers[size_t(j)]) : style.rgb;
        matching +=
            t::countColour(image, QColor(rgb[0], rgb[1], rgb[2]), QRect(*at - QPoint(2, 2), QSize(5, 5)), 10) > 0;
      }
      qInfo() << style.name() << matching << "of" << inView << "joints in its colour";
      QVERIFY(inView >= 15);
      if (style.perFinger) {
        // Random weights may put the fused joints on top of one another: each finger's colour still shows.
        for (hv::Finger finger :
             {hv::Finger::Thumb, hv::Finger::Index, hv::Finger::Middle, hv::Finger::Ring, hv::Finger::Little}) {
          const auto rgb = hv::fingerColour(finger);
          QVERIFY2(t::countColour(image, QColor(rgb[0], rgb[1], rgb[2]), {}, 10) > 3,
                   qPrintable(QString("finger %1").arg(int(finger))));
        }
      } else {
        QVERIFY2(matching >= inView - 1,
                 qPrintable(QString("%1: %2 of %3").arg(style.name()).arg(matching).arg(inView)));
      }
      f.scene.setSkeletonVisible(k.skeleton, false);
    }
  }

  // Every bone has a dark outline, so that it stands out from the cloud behind it whatever the depth
  // colour there (the corrected skeleton's magenta vanished into the cloud's magenta): across each bone,
  // the first pixel past its colour is the outline's near-black, neither the cloud nor the background.
  void everyBoneHasADarkOutline() {
    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    const Eigen::MatrixX3d corrected = correctEveryJoint(f);
    f.scene.lookThroughOriginalCamera();
    using hv::widgets::SkeletonRole;
    const hv::JointLayout& layout = hv::JointLayout::handView21();
    const struct {
      Skeleton skeleton;
      SkeletonRole role;
      Eigen::MatrixX3d joints;
    } cases[] = {{Skeleton::Truth, SkeletonRole::Truth, *f.document.groundTruth()},
                 {Skeleton::Corrected, SkeletonRole::Corrected, corrected}};
    // (The random weights' estimates may put their joints on top of one another: no bone to look across.)
    for (const auto& k : cases) {
      f.scene.setSkeletonVisible(k.skeleton, true);
      const QImage image = f.scene.grabImage();
      const hv::widgets::SkeletonStyle& style = hv::widgets::skeletonStyle(k.role);
      int sides = 0, outlined = 0;
      QStringList seen;
      for (const auto& [a, b] : layout.bones) {
        const auto pa = project(f.scene, k.joints.row(a).transpose(), image);
        const auto pb = project(f.scene, k.joints.row(b).transpose(), image);
        if (!pa || !pb) continue;
        const QPointF along = QPointF(*pb - *pa);
        const double length = std::hypot(along.x(), along.y());
        if (length < 12) continue;  // too short to leave the joints' balls
        const QColor colour = style.colour();
        auto isBone = [&](QPoint q) {
          const QColor c = image.pixelColor(q);
          return std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                     std::abs(c.blue() - colour.blue()) <=
                 30;
        };
        const QPointF middle = QPointF(*pa + *pb) / 2, across(-along.y() / length, along.x() / length);
        if (!isBone(middle.toPoint())) continue;  // another bone crosses there
        for (int side : {-1, 1}) {
          for (int step = 1; step <= 10; ++step) {
            const QPoint q = (middle + side * step * across).toPoint();
            if (!image.rect().contains(q)) break;
            if (isBone(q)) continue;
            ++sides;
            const QColor c = image.pixelColor(q);
            outlined += luma(c) < 24;
            if (seen.size() < 6) seen << QString("(%1,%2,%3)").arg(c.red()).arg(c.green()).arg(c.blue());
            break;
          }
        }
      }
      qInfo() << style.name() << outlined << "of" << sides << "bone sides outlined";
      QVERIFY2(sides >= 12, qPrintable(QString("%1: %2 bone sides").arg(style.name()).arg(sides)));
      QVERIFY2(outlined >= sides * 9 / 10, qPrintable(QString("%1: %2 of %3 sides outlined; beside the bones %4")
                                                          .arg(style.name())
                                                          .arg(outlined)
                                                          .arg(sides)
                                                          .arg(seen.join(" "))));
      f.scene.setSkeletonVisible(k.skeleton, false);
    }
  }

  // A second run (another model's results) puts its fused estimate in the scene in a fifth style: its own
  // hue, far from the other four and the finger palette, at its joints, with its row in the legend; it
  // goes with the run, and hides like the others.
  void secondRunsSkeletonIsDrawn() {
    using hv::widgets::SkeletonRole;
    const hv::widgets::SkeletonStyle& style = hv::widgets::skeletonStyle(SkeletonRole::SecondRun);
    const QColor second = style.colour();
    auto distance = [](const QColor& a, const QColor& b) {
      return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
    };
    for (SkeletonRole other :
         {SkeletonRole::Truth, SkeletonRole::Fused, SkeletonRole::Picked, SkeletonRole::Corrected}) {
      QVERIFY(distance(hv::widgets::skeletonStyle(other).colour(), second) > 120);
      QVERIFY(!hv::widgets::skeletonStyle(other).squareJoints);
    }
    for (hv::Finger finger :
         {hv::Finger::Thumb, hv::Finger::Index, hv::Finger::Middle, hv::Finger::Ring, hv::Finger::Little}) {
      const auto rgb = hv::fingerColour(finger);
      QVERIFY(distance(QColor(rgb[0], rgb[1], rgb[2]), second) > 120);
    }
    QVERIFY(style.squareJoints);

    Fixture f;
    QVERIFY(setUp(f));
    hideSkeletons(f.scene);
    f.scene.setSkeletonVisible(Skeleton::SecondRun, true);
    f.scene.lookThroughOriginalCamera();
    QVERIFY(!f.scene.isSkeletonShown(Skeleton::SecondRun));  // no second run yet
    QCOMPARE(t::countColour(f.scene.grabImage(), second, {}, 10), 0);
    f.document.openSecondRun(writeSecondRun(f.document, dir_.filePath("scene-second-run.json")));
    const std::optional<hv::Estimate> estimate = f.document.secondRunEstimate();
    QVERIFY(estimate);
    QVERIFY(f.scene.isSkeletonShown(Skeleton::SecondRun));
    const QImage image = f.scene.grabImage();
    int inView = 0, matching = 0;
    for (int j = 0; j < 21; ++j) {
      const std::optional<QPoint> at = project(f.scene, estimate->xyzMm.row(j).transpose(), image);
      if (!at) continue;
      ++inView;
      matching += t::countColour(image, second, QRect(*at - QPoint(2, 2), QSize(5, 5)), 10) > 0;
    }
    qInfo() << "second run:" << matching << "of" << inView << "joints in its colour";
    QVERIFY(inView >= 15 && matching >= inView - 1);
    const QRect legend = f.scene.legendRect();
    QVERIFY2(t::countColour(image, second, legend, 10) > 10, "the legend has no row for the second run");
    QVERIFY2(t::countColour(image, second, {}, 10) > t::countColour(image, second, legend, 10) + 20,
             "the second run's skeleton is not drawn");
    // Another frame: its own estimate of that frame.
    f.document.showFrame(1);
    QVERIFY(t::waitForAnalysis(f.document, 1));
    const std::optional<hv::Estimate> next = f.document.secondRunEstimate();
    QVERIFY(next);
    const QImage stepped = f.scene.grabImage();
    const std::optional<QPoint> tip = project(f.scene, next->xyzMm.row(0).transpose(), stepped);
    QVERIFY(tip && t::countColour(stepped, second, QRect(*tip - QPoint(2, 2), QSize(5, 5)), 10) > 0);
    f.scene.setSkeletonVisible(Skeleton::SecondRun, false);
    QCOMPARE(t::countColour(f.scene.grabImage(), second, {}, 10), 0);
    f.scene.setSkeletonVisible(Skeleton::SecondRun, true);
    QVERIFY(t::countColour(f.scene.grabImage(), second, {}, 10) > 20);
    f.document.closeSecondRun();
    QVERIFY(!f.scene.isSkeletonShown(Skeleton::SecondRun));
    QCOMPARE(t::countColour(f.scene.grabImage(), second, {}, 10), 0);
  }

  // The legend is drawn by VTK: the image the screenshot export takes (grabImage) carries the colour
  // map's ramp and, in compare mode, the three pick colours.
  void legendIsInTheExportedImage() {
    Fixture f;
    QVERIFY(setUp(f));
    const QImage image = f.scene.grabImage();
    const QRect legend = f.scene.legendRect();
    QVERIFY(!legend.isEmpty() && image.rect().contains(legend));
    for (double v : {0.0, 0.5, 1.0}) {
      const QColor c = hv::widgets::ConfidenceColorMap::colour(v);
      QVERIFY2(t::countColour(image, c, legend, 4) >= 10,
               qPrintable(QString("the ramp's %1 is not in the image").arg(v)));
    }
    QCOMPARE(t::countColour(image, QColor(60, 220, 255), legend, 4), 0);
    f.document.setCompareMode(true);
    const QImage compared = f.scene.grabImage();
    for (const QColor& c : {QColor(255, 255, 255), QColor(60, 220, 255), QColor(255, 150, 40)})
      QVERIFY2(t::countColour(compared, c, f.scene.legendRect(), 4) >= 20, qPrintable(c.name()));
  }

  // Named viewpoints and looking through a camera move there in a short animation, then stop there.
  void viewpointsAnimateThere() {
    Fixture f;
    QVERIFY(setUp(f));
    f.scene.setCameraAnimationMs(300);
    f.scene.lookThroughVirtualCamera(20);
    QVERIFY(f.scene.isCameraMoving());
    const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    const Eigen::Vector3d target = hv::CameraRigLayer::cameraCentre(rig, 20, c);
    QVERIFY((pose(f.scene).position - target).norm() > 1);
    QTRY_VERIFY_WITH_TIMEOUT(!f.scene.isCameraMoving(), 2000);
    QVERIFY((pose(f.scene).position - target).norm() < 1e-6);
    f.scene.setCameraAnimationMs(0);
    f.scene.showViewpoint(SceneView::Viewpoint::Side);
    const Pose side = pose(f.scene);
    QVERIFY(std::abs((side.position - side.focal).normalized().x()) > 0.99);  // from the side, level
    f.scene.showViewpoint(SceneView::Viewpoint::Top);
    const Pose top = pose(f.scene);
    QVERIFY((top.position - top.focal).normalized().y() < -0.99);  // from above: -y is up in the camera frame
  }

  // Teaching mode moves the scene from stage to stage: the depth image from the original camera, the
  // cloud turning, the rig overview, the flight to a virtual camera, and back to the user's view settings
  // Teaching mode ends where it began: a camera the user had placed comes back, and one the scene had
  // placed (the overview) is the overview again, framed for the picture as it is then.
  void endingTeachingModeGivesTheCameraBack() {
    Fixture f;
    QVERIFY(setUp(f));
    f.scene.showViewpoint(SceneView::Viewpoint::Side);
    const Pose side = pose(f.scene);
    f.scene.showTeachingStage(hv::widgets::PipelineStrip::Depth);
    QVERIFY(!same(pose(f.scene), side));
    f.scene.showTeachingStage(hv::widgets::PipelineStrip::Cameras);
    f.scene.showTeachingStage(-1);
    QVERIFY2(same(pose(f.scene), side), "not the side view the user had chosen");
    f.scene.resetCamera();  // the overview, the scene's own
    f.scene.showTeachingStage(hv::widgets::PipelineStrip::Depth);
    f.scene.resize(480, 640);
    QApplication::processEvents();
    f.scene.showTeachingStage(-1);
    const Pose back = pose(f.scene);
    f.scene.resetCamera();
    QVERIFY2(same(back, pose(f.scene)), "not the overview for the new shape");
  }

  // at the end.
  void teachingStagesMoveTheCamera() {
    Fixture f;
    QVERIFY(setUp(f));
    using Stage = hv::widgets::PipelineStrip::Stage;
    f.scene.showTeachingStage(Stage::Depth);
    QVERIFY(pose(f.scene).position.norm() < 1e-6);  // the original camera, at the origin
    QCOMPARE(f.scene.cameraAt(QPoint(320, 240)), -1);
    f.scene.showTeachingStage(Stage::PointCloud);
    const Pose turning = pose(f.scene);
    QVERIFY(f.scene.isCameraMoving());
    QTest::qWait(250);
    QVERIFY2(!same(pose(f.scene), turning, 1), "the cloud does not turn");
    f.scene.showTeachingStage(Stage::Cameras);
    QVERIFY(!f.scene.isCameraMoving());
    const Pose cameras = pose(f.scene);
    f.scene.showTeachingStage(-1);
    QTest::keyClick(&f.scene, Qt::Key_R);
    // The overview's direction (its distance leaves room for whichever legend the stage shows).
    const Pose overview = pose(f.scene);
    QVERIFY2(
        ((cameras.position - cameras.focal).normalized() - (overview.position - overview.focal).normalized()).norm() <
            1e-6,
        "the cameras stage is not the rig overview");
    f.scene.showTeachingStage(Stage::Views);
    const int shown = f.document.currentEstimate()->views.front();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    QVERIFY(
        (pose(f.scene).position - hv::CameraRigLayer::cameraCentre(hv::VirtualCameraRig::grid25(), shown, c)).norm() <
        1e-6);
    f.scene.showTeachingStage(Stage::TopN);
    QVERIFY(!f.scene.labelledViews().empty());
    f.scene.showTeachingStage(Stage::Confidences);
    QVERIFY(f.scene.labelledViews().empty());  // the top-N lights up in its own stage
    f.scene.showTeachingStage(Stage::Fused);
    QVERIFY(f.scene.isSkeletonShown(Skeleton::Fused));
    QVERIFY(!f.scene.isSkeletonShown(Skeleton::Picked));
    f.scene.setSkeletonVisible(Skeleton::Fused, false);
    f.scene.showTeachingStage(-1);
    QVERIFY(f.scene.isSkeletonShown(Skeleton::Fused));  // the user's choice from before teaching mode
    QVERIFY(f.scene.isSkeletonShown(Skeleton::Truth));
    QVERIFY(!f.scene.isCameraMoving());
  }

  // A stage chosen before the frame's analysis (the studio's --teaching) takes the scene there once the
  // analysis comes, instead of the default overview; its skeletons wait for their stage from the start.
  void aStageChosenEarlyTakesEffectWithTheAnalysis() {
    Fixture f;
    QVERIFY(setUp(f, false));
    using Stage = hv::widgets::PipelineStrip::Stage;
    f.scene.showTeachingStage(Stage::Views);
    QVERIFY(!f.scene.isSkeletonShown(Skeleton::Truth));  // ground truth comes with the frame, shown at Fused only
    QVERIFY(t::waitForAnalysis(f.document, 0));
    QCoreApplication::processEvents();
    const int shown = f.document.currentEstimate()->views.front();
    const Eigen::Vector3d c = f.document.currentAnalysis()->crop.centreXyzMm;
    QVERIFY2(
        (pose(f.scene).position - hv::CameraRigLayer::cameraCentre(hv::VirtualCameraRig::grid25(), shown, c)).norm() <
            1e-6,
        "the early stage's camera was not applied when the analysis came");
    QVERIFY(!f.scene.isSkeletonShown(Skeleton::Fused));
  }
};

int main(int argc, char** argv) {
  hv::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  SceneViewTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "SceneViewTest.moc"
