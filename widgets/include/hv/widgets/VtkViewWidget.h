// A Qt 6 QOpenGLWidget that hosts a VTK render window (Debian's VTK Qt module is built for Qt 5).
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <QImage>
#include <QOpenGLWidget>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyleTrackballCamera;
class vtkRenderer;
class vtkCallbackCommand;
class vtkObject;

namespace hv {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // VTK 9.1 needs an OpenGL 3.2 core context: call before the QApplication is created.
  static void setDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // Fits the camera to everything visible (also bound to the 'r' key).
  virtual void resetCamera();
  // Renders now and returns the widget's pixels (device pixels), e.g. for screenshots.
  QImage grabImage();

 signals:
  void cameraChanged();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width, int height) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  static void onWindowEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
  void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers);

  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkNew<vtkInteractorStyleTrackballCamera> style_;
  vtkNew<vtkCallbackCommand> callback_;
  bool initialised_ = false;
  bool painting_ = false;  // inside paintGL: VTK's end-of-frame event must not ask for yet another paint
};

}  // namespace hv
