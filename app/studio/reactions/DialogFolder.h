// Where the studio's file dialogs start: the folder last used for that kind of file, else the open
// recording's folder, else the home folder; never the working directory the studio was started from.
#pragma once

#include <QString>

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class DialogFolder {
 public:
  // `kind` names a kind of file ("recording", "model", "results", "screenshot", ...). With `fileName`, the
  // path a save dialog proposes: that name in the folder.
  static QString start(const QString& kind, const widgets::StudioDocument* document, const QString& fileName = {});
  // After a dialog returned `chosen` (a file, or a folder a folder dialog opened): its folder, for next time.
  static void remember(const QString& kind, const QString& chosen);
};

}  // namespace hv::studio
