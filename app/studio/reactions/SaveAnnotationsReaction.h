// File › Save Annotations (Ctrl+S): the sidecar, asking before overwriting one changed on disk.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class SaveAnnotationsReaction : public QObject {
  Q_OBJECT

 public:
  SaveAnnotationsReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter);
  // False (having said why) when nothing was saved; batch mode never overwrites a sidecar changed on disk.
  bool save();

 private:
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
