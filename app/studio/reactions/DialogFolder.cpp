// The file dialogs' starting folders, remembered in QSettings per kind.
#include "reactions/DialogFolder.h"

#include "hv/widgets/StudioDocument.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace hv::studio {

namespace {
QString key(const QString& kind) { return QStringLiteral("dialogFolders/") + kind; }
}  // namespace

QString DialogFolder::start(const QString& kind, const widgets::StudioDocument* document, const QString& fileName) {
  QString folder = QSettings().value(key(kind)).toString();
  if (folder.isEmpty() || !QFileInfo(folder).isDir()) {
    folder.clear();
    if (document && document->isOpen()) {
      const QFileInfo open(document->path());
      // A recording folder's own folder holds its neighbours; a single image's folder holds it.
      folder = open.isDir() && kind == QLatin1String("recording") ? open.absolutePath()
               : open.isDir()                                     ? open.absoluteFilePath()
                                                                  : open.absolutePath();
    }
    if (folder.isEmpty()) folder = QDir::homePath();
  }
  return fileName.isEmpty() ? folder : QDir(folder).filePath(fileName);
}

void DialogFolder::remember(const QString& kind, const QString& chosen) {
  if (chosen.isEmpty()) return;
  const QFileInfo info(chosen);
  // A chosen folder (a recording, a model) is remembered by the folder it sits in: the next dialog
  // shows it among its neighbours.
  QSettings().setValue(key(kind), info.absolutePath());
}

}  // namespace hv::studio
