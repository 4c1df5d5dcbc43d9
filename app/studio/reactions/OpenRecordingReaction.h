// File › Open… (a depth image) and File › Open Folder… (a recording or a folder of depth PNGs).
#pragma once

#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class OpenRecordingReaction : public QObject {
  Q_OBJECT

 public:
  enum class Kind { File, Folder };
  OpenRecordingReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter, Kind kind);

  // Opens `path` as the document's recording and remembers it in File › Open Recent; on failure says why
  // and keeps what was open. Every way of opening a recording (menus, recent files, drops, the command
  // line) goes through here.
  static bool open(widgets::StudioDocument* document, StatusReporter* reporter, const QString& path);
};

}  // namespace hv::studio
