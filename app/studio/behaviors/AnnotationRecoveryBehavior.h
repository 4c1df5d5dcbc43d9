// When a recording opens: where its annotation sidecar lives (said when it had to move) and, when the
// studio last closed without saving them, the autosaved annotations offered back, over the window with
// the recording's first frame in it (not the one that still says no recording is open).
#pragma once

#include <QObject>

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class AnnotationRecoveryBehavior : public QObject {
  Q_OBJECT

 public:
  AnnotationRecoveryBehavior(widgets::StudioDocument* document, StatusReporter* reporter, QObject* parent);

 private:
  void offerRecovery();
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  bool opened_ = false;  // a recording opened whose first frame is still to come
};

}  // namespace hv::studio
