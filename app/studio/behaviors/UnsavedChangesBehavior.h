// Changed annotations are never lost on close: the window shows [*] while they are unsaved, and closing
// asks to save, discard or cancel (batch mode keeps them in the autosave file instead of asking).
#pragma once

#include <QObject>

class QMainWindow;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class SaveAnnotationsReaction;
class StatusReporter;

class UnsavedChangesBehavior : public QObject {
  Q_OBJECT

 public:
  UnsavedChangesBehavior(QMainWindow* window, widgets::StudioDocument* document, SaveAnnotationsReaction* save,
                         StatusReporter* reporter);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool mayClose();
  widgets::StudioDocument* document_;
  SaveAnnotationsReaction* save_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
