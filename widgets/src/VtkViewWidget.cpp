// The Qt 6 <-> VTK adapter. VTK renders into its own framebuffer inside Qt's context; paintGL blits it
// into the widget's framebuffer. See docs/platform.md for why each step is needed.
#include "hv/widgets/VtkViewWidget.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>  // the GL enums (GLEW would clash with Qt's GL headers)
#include <QSurfaceFormat>
#include <QWheelEvent>

namespace hv {

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  window_->SetReadyForRendering(false);  // until Qt has made a context in initializeGL
  window_->SetFrameBlitModeToNoBlit();   // we blit in paintGL, into Qt's framebuffer
  window_->SetMultiSamples(0);
  window_->AddRenderer(renderer_);
  interactor_->SetRenderWindow(window_);
  interactor_->SetInteractorStyle(style_);
  // The interactor must not render outside paintGL: it asks for a repaint instead.
  interactor_->EnableRenderOff();

  callback_->SetClientData(this);
  callback_->SetCallback(&VtkViewWidget::onWindowEvent);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, callback_);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, callback_);
  window_->AddObserver(vtkCommand::WindowFrameEvent, callback_);
  interactor_->AddObserver(vtkCommand::RenderEvent, callback_);
}

VtkViewWidget::~VtkViewWidget() {
  // Release VTK's OpenGL objects while Qt's context still exists.
  if (initialised_) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->RemoveObserver(callback_);
  interactor_->RemoveObserver(callback_);
}

void VtkViewWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return window_; }

void VtkViewWidget::resetCamera() {
  renderer_->ResetCamera();
  emit cameraChanged();
  update();
}

QImage VtkViewWidget::grabImage() { return grabFramebuffer(); }

void VtkViewWidget::onWindowEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
  auto* self = static_cast<VtkViewWidget*>(clientData);
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Qt's *context* on its surface; QOpenGLWidget::makeCurrent() would also bind Qt's framebuffer
      // behind VTK's back.
      if (QOpenGLContext* context = self->context()) context->makeCurrent(context->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = self->context() != nullptr && QOpenGLContext::currentContext() == self->context();
      break;
    case vtkCommand::WindowFrameEvent:
      // A frame VTK rendered on its own (outside paintGL) still has to reach the screen. The frames paintGL
      // renders end with this event too; asking for another paint there would repaint forever, a core
      // and most of the GUI thread's time spent redrawing an unchanged scene.
      if (!self->painting_) self->update();
      break;
    case vtkCommand::RenderEvent:
      self->update();
      emit self->cameraChanged();
      break;
    default:
      break;
  }
}

void VtkViewWidget::initializeGL() {
  window_->SetOwnContext(false);
  window_->SetReadyForRendering(true);
  window_->GetState()->Reset();
  window_->OpenGLInitContext();
  const qreal ratio = devicePixelRatioF();
  window_->SetSize(int(width() * ratio), int(height() * ratio));
  interactor_->SetSize(int(width() * ratio), int(height() * ratio));
  interactor_->Initialize();
  initialised_ = true;
}

void VtkViewWidget::resizeGL(int width, int height) {
  const qreal ratio = devicePixelRatioF();
  window_->SetSize(int(width * ratio), int(height * ratio));
  interactor_->SetSize(int(width * ratio), int(height * ratio));
}

void VtkViewWidget::paintGL() {
  vtkOpenGLState* state = window_->GetState();
  // Qt changed GL state since VTK's last frame: forget VTK's cached state, or the image comes out black.
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  painting_ = true;
  window_->Render();
  painting_ = false;
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const int* size = window_->GetSize();
  window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // The widget is composited with its alpha: make it opaque.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0, 0, 0, 1);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->Pop();
}

void VtkViewWidget::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers) {
  const qreal ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(int(position.x() * ratio), int(position.y() * ratio),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0);
}

namespace {
// The interactor event for a Qt button going down or up; 0 for buttons VTK does not handle.
unsigned long buttonEvent(Qt::MouseButton button, bool press) {
  switch (button) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return 0;
  }
}
}  // namespace

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  if (const unsigned long id = buttonEvent(event->button(), true)) interactor_->InvokeEvent(id);
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  if (const unsigned long id = buttonEvent(event->button(), false)) interactor_->InvokeEvent(id);
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  event->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* event) {
  // Only 'r' is forwarded: VTK's other single-key bindings (wireframe, stereo, exit) would surprise users.
  if (event->key() == Qt::Key_R && event->modifiers() == Qt::NoModifier) {
    resetCamera();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

}  // namespace hv
