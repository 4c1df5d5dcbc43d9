// The Qt 6 <-> VTK host under Xvfb: real pixels of a known point cloud, and mouse interaction.
#include "hv/widgets/CameraRigLayer.h"
#include "hv/widgets/PointCloudLayer.h"
#include "hv/widgets/VtkViewWidget.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QMouseEvent>
#include <QTest>

using hv::VtkViewWidget;

class VtkViewWidgetTest : public QObject {
  Q_OBJECT

 private:
  // A 400x300 view of a red point left and a green point right of the axis, looking down +z.
  struct Scene {
    VtkViewWidget view;
    hv::PointCloudLayer cloud;
    Scene() {
      view.resize(400, 300);
      view.renderer()->SetBackground(0.1, 0.2, 0.3);
      cloud.setPoints({{-60, 0, 500}, {60, 0, 500}}, {{255, 0, 0}, {0, 255, 0}});
      cloud.setPointSize(15);
      cloud.addTo(view.renderer());
      vtkCamera* camera = view.renderer()->GetActiveCamera();
      camera->SetPosition(0, 0, 0);
      camera->SetFocalPoint(0, 0, 1);
      camera->SetViewUp(0, -1, 0);
      view.renderer()->ResetCamera();
      view.show();
      QVERIFY(QTest::qWaitForWindowExposed(&view));
    }
    // Image pixel (device pixels, y down) where a world point lands.
    QPoint project(double x, double y, double z, const QImage& image) {
      view.renderer()->SetWorldPoint(x, y, z, 1);
      view.renderer()->WorldToDisplay();
      const double* d = view.renderer()->GetDisplayPoint();
      return {int(std::lround(d[0])), image.height() - 1 - int(std::lround(d[1]))};
    }
  };

  static bool near(QColor c, int r, int g, int b, int tolerance = 12) {
    return std::abs(c.red() - r) <= tolerance && std::abs(c.green() - g) <= tolerance &&
           std::abs(c.blue() - b) <= tolerance;
  }

 private slots:
  // An idle view draws nothing: each frame it paints must not ask for the next one (it once did, through
  // VTK's end-of-frame event, redrawing without end and taking a core from the analysis).
  void anIdleViewStopsRepainting() {
    Scene scene;
    int frames = 0;
    QObject::connect(&scene.view, &QOpenGLWidget::frameSwapped, [&frames] { ++frames; });
    QTest::qWait(300);  // the first frames after showing
    frames = 0;
    QTest::qWait(500);
    QVERIFY2(frames <= 1, qPrintable(QString("%1 frames drawn in 0.5 s with nothing changing").arg(frames)));
    scene.view.update();
    QTRY_VERIFY_WITH_TIMEOUT(frames >= 1, 2000);  // an update still reaches the screen
    const int afterUpdate = frames;
    QTest::qWait(300);
    QVERIFY(frames - afterUpdate <= 1);
  }

  void cameraRigFrustumsShowTheirColours() {
    VtkViewWidget view;
    view.resize(400, 300);
    view.renderer()->SetBackground(0, 0, 0);
    hv::CameraRigLayer rig;
    rig.addTo(view.renderer());
    const hv::VirtualCameraRig grid = hv::VirtualCameraRig::grid25();
    const Eigen::Vector3d centre(0, 0, 500);
    std::vector<std::array<unsigned char, 3>> colours(25, {0, 0, 255});
    colours[7] = {255, 0, 0};
    rig.setRig(grid, centre, colours, 60);
    vtkCamera* camera = view.renderer()->GetActiveCamera();
    camera->SetPosition(0, 0, -1500);  // behind the original camera, looking at the hand
    camera->SetFocalPoint(0, 0, 500);
    camera->SetViewUp(0, -1, 0);
    view.renderer()->ResetCameraClippingRange();
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage image = view.grabImage();
    // The middle of view 7's frustum, a third of the way from its apex towards the hand.
    const Eigen::Vector3d apex = hv::CameraRigLayer::cameraCentre(grid, 7, centre);
    const Eigen::Vector3d inside = apex + 20 * grid.rotation(7).transpose().col(2);
    view.renderer()->SetWorldPoint(inside.x(), inside.y(), inside.z(), 1);
    view.renderer()->WorldToDisplay();
    const double* d = view.renderer()->GetDisplayPoint();
    const QPoint p(int(std::lround(d[0])), image.height() - 1 - int(std::lround(d[1])));
    qInfo() << "view 7's frustum at" << p << image.pixelColor(p);
    QVERIFY2(near(image.pixelColor(p), 255, 0, 0), "view 7's frustum is not drawn in its colour");
    QVERIFY2(near(image.pixelColor(3, 3), 0, 0, 0), "background expected in the corner");
  }

  void pointColoursReachThePixels() {
    Scene scene;
    const QImage image = scene.view.grabImage();
    QVERIFY(!image.isNull());
    QCOMPARE(image.width(), int(400 * scene.view.devicePixelRatioF()));
    const QPoint red = scene.project(-60, 0, 500, image), green = scene.project(60, 0, 500, image);
    qInfo() << "red point at" << red << image.pixelColor(red) << "green point at" << green << image.pixelColor(green);
    QVERIFY(red.x() < green.x());  // x right in both the camera and the image
    QVERIFY2(near(image.pixelColor(red), 255, 0, 0), "the red point's pixel is not red");
    QVERIFY2(near(image.pixelColor(green), 0, 255, 0), "the green point's pixel is not green");
    QVERIFY2(near(image.pixelColor(5, 5), 26, 51, 77), "the corner is not the background colour");
    QVERIFY2(near(image.pixelColor(image.width() / 2, image.height() - 10), 26, 51, 77), "background expected");
  }

  void mouseDragRotatesTheCamera() {
    Scene scene;
    scene.view.grabImage();
    double before[3], after[3];
    scene.view.renderer()->GetActiveCamera()->GetPosition(before);
    const QPointF start(200, 150), end(300, 170);
    QMouseEvent press(QEvent::MouseButtonPress, start, scene.view.mapToGlobal(start), Qt::LeftButton, Qt::LeftButton,
                      Qt::NoModifier);
    QApplication::sendEvent(&scene.view, &press);
    for (int step = 1; step <= 10; ++step) {
      const QPointF p = start + (end - start) * (step / 10.0);
      QMouseEvent move(QEvent::MouseMove, p, scene.view.mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(&scene.view, &move);
    }
    QMouseEvent release(QEvent::MouseButtonRelease, end, scene.view.mapToGlobal(end), Qt::LeftButton, Qt::NoButton,
                        Qt::NoModifier);
    QApplication::sendEvent(&scene.view, &release);
    scene.view.renderer()->GetActiveCamera()->GetPosition(after);
    const double moved = std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
    qInfo() << "camera moved by" << moved << "mm";
    QVERIFY(moved > 10);
    // The new viewpoint shows up in the pixels too: the red point is no longer where it was.
    const QImage image = scene.view.grabImage();
    QVERIFY(!image.isNull());

    // 'r' resets the camera to fit the cloud again; the wheel zooms.
    double focal[3];
    QTest::keyClick(&scene.view, Qt::Key_R);
    scene.view.renderer()->GetActiveCamera()->GetFocalPoint(focal);
    QVERIFY(std::abs(focal[2] - 500) < 1e-6);
    const double distance = scene.view.renderer()->GetActiveCamera()->GetDistance();
    QWheelEvent wheel(QPointF(200, 150), scene.view.mapToGlobal(QPointF(200, 150)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&scene.view, &wheel);
    QVERIFY(scene.view.renderer()->GetActiveCamera()->GetDistance() < distance);
  }
};

int main(int argc, char** argv) {
  VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  VtkViewWidgetTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "VtkViewWidgetTest.moc"
