// The frame dock: which frame of which recording is shown, its size and camera, how many points the
// scene draws and where the analysis found the hand.
#pragma once

#include <QLabel>

namespace hv::widgets {

class SceneView;
class StudioDocument;

class FrameInfoPanel : public QLabel {
  Q_OBJECT

 public:
  FrameInfoPanel(StudioDocument* document, const SceneView* scene, QWidget* parent = nullptr);

 private:
  void refresh();
  StudioDocument* document_;
  const SceneView* scene_;
};

}  // namespace hv::widgets
