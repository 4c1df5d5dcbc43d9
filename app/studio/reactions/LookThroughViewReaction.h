// View › Look Through View…: the scene's camera flies to virtual camera k, chosen by number.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class SceneView;
class StudioDocument;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class LookThroughViewReaction : public QObject {
  Q_OBJECT

 public:
  LookThroughViewReaction(QAction* action, widgets::SceneView* scene, widgets::StudioDocument* document,
                          StatusReporter* reporter);
};

}  // namespace hv::studio
