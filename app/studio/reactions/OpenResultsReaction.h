// File › Open Results… (analyze --full output, .h5 or JSON, into the analyses: every frame in it known
// without a network) and File › Compare with Run… (a second run beside ours: the timeline's difference,
// Next Biggest Disagreement, its metrics beside ours).
#pragma once

#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class OpenResultsReaction : public QObject {
  Q_OBJECT

 public:
  enum class Kind { Results, SecondRun };
  OpenResultsReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter, Kind kind);
  // Opens `path`; a file that does not fit the recording is refused with the reason. True when opened.
  bool open(const QString& path);

 private:
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
  Kind kind_;
};

}  // namespace hv::studio
