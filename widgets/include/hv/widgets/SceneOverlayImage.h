// A Qt-painted image drawn by VTK in a scene's 2D overlay: the legend, the camera labels. Drawn by VTK,
// not laid over the widget by Qt, so that every grab of the render window (screenshots, video frames)
// carries it; painted by Qt so that any language's text renders in the studio's font.
#pragma once

#include <vtkNew.h>
#include <Eigen/Core>
#include <QImage>
#include <QSize>

class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkTexture;
class vtkTexturedActor2D;

namespace hv {

class SceneOverlayImage {
 public:
  SceneOverlayImage();
  ~SceneOverlayImage();

  void addTo(vtkRenderer* renderer);
  // The image in device pixels, drawn 1:1.
  void setImage(const QImage& image);
  // Pinned by its top-left corner at viewport pixel (x, y), measured from the top-left corner.
  void setTopLeft(int x, int y, int viewportHeight);
  // Pinned to a point of the scene: its bottom edge centred `liftPx` device pixels above where `xyz` lands.
  void setAnchor(const Eigen::Vector3d& xyz, double liftPx);
  void setVisible(bool visible);
  bool isVisible() const;
  QSize size() const { return size_; }

 private:
  void setQuad(double x0, double y0);
  vtkNew<vtkImageData> pixels_;
  vtkNew<vtkTexture> texture_;
  vtkNew<vtkPolyData> quad_;
  vtkNew<vtkTexturedActor2D> actor_;
  QSize size_;
};

}  // namespace hv
