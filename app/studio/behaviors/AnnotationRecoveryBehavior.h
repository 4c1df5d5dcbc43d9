// When a recording opens: where its annotation sidecar lives (said when it had to move) and, when the
// studio last closed without saving them, the autosaved annotations offered back.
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
};

}  // namespace hv::studio
