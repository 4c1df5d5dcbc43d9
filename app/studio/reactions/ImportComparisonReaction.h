// File › Import Results for Comparison…: other methods' UVD result files for the open recording, scored
// against its ground truth (in the background) and drawn on the metrics' success curve beside ours.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class ImportComparisonReaction : public QObject {
  Q_OBJECT

 public:
  ImportComparisonReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter);

  // Scores the files one after the other; finished() after each. A file that does not fit the recording
  // is refused with the reason.
  void import(const QStringList& paths);

 signals:
  void finished(bool imported);

 private:
  void next();
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  QStringList queue_;
  bool running_ = false;
};

}  // namespace hv::studio
