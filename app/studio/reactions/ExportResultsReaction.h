// File › Export Results of This Frame… / of All Frames…: per-frame results (.json, .csv or UVD .txt) with
// the current selection options, through the same RecordingAnalyzer as `handview analyze`, in the background.
#pragma once

#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class ExportResultsReaction : public QObject {
  Q_OBJECT

 public:
  enum class Frames { Current, All };
  ExportResultsReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter, Frames frames);

  // Starts writing `path`; finished() follows. A cancelled or failed export writes nothing.
  void exportTo(const QString& path);

 signals:
  void finished(bool written);

 private:
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  Frames frames_;
};

}  // namespace hv::studio
