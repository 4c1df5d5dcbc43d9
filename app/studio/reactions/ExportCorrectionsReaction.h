// File › Export Corrected Joints…: the corrections as ground truth, UVD text (.txt) or a HandView recording.
#pragma once

#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class ExportCorrectionsReaction : public QObject {
  Q_OBJECT

 public:
  ExportCorrectionsReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter);
  // UVD text for a .txt path, otherwise a HandView recording folder. False (having said why) on failure.
  bool exportTo(const QString& path);

 private:
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
