// A folder or file dropped on the window opens: a model bundle (model.json inside) as the model,
// anything else as a recording.
#pragma once

#include <QObject>

class QWidget;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class DropToOpenBehavior : public QObject {
  Q_OBJECT

 public:
  DropToOpenBehavior(QWidget* window, widgets::StudioDocument* document, StatusReporter* reporter);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
