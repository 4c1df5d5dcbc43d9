// The frame dock: which frame of which recording is shown, its size and camera, how many points the
// scene draws, where the analysis found the hand and which locator placed the crop there.
#pragma once

#include <QLabel>

class QTextDocument;

namespace hv::widgets {

class SceneView;
class StudioDocument;

class FrameInfoPanel : public QLabel {
  Q_OBJECT

 public:
  FrameInfoPanel(StudioDocument* document, const SceneView* scene, QWidget* parent = nullptr);
  // What placed the current frame's crop, in the words of FrameResult::centreBy: gt, file, depth,
  // refined or seed (the user's click); empty with nothing open.
  QString centreBy() const;
  // The height, at `width`, of the lines that say which frame this is, where the hand is and what placed
  // the crop: the part of the panel the dock always shows.
  int essentialHeightForWidth(int width) const;
  // The tallest height, at `width`, of at most `atMost` pixels at which a line of the panel ends: where
  // the dock must scroll it shows whole lines, never half of one.
  int wholeLinesHeight(int width, int atMost) const;

 private:
  void refresh();
  // Where the label's text lies at `width`, as the label draws it; returns the pixels around it.
  int layOut(QTextDocument& doc, const QString& html, int width) const;
  StudioDocument* document_;
  const SceneView* scene_;
  QString essential_;
};

}  // namespace hv::widgets
