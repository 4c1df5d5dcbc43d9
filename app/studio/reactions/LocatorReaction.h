// Analysis › Hand Locator: what centres the crops, as `handview analyze --locator` does: the ground truth
// where a frame has it (else the automatic locator), the automatic locator alone (depth, refined by the
// model's learned refinement when it has one), or a file of per-frame centres (V2V-PoseNet's).
#pragma once

#include <QObject>

class QAction;
class QActionGroup;
class QMenu;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class LocatorReaction : public QObject {
  Q_OBJECT

 public:
  LocatorReaction(QMenu* menu, widgets::StudioDocument* document, StatusReporter* reporter);
  // Centres the crops by `name` (gt, auto, default or file:PATH, as --locator); false, said, when it cannot.
  bool choose(const QString& name);

 private:
  void showChosen();

  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  QActionGroup* group_;
  QAction *truth_, *automatic_, *file_;
};

}  // namespace hv::studio
