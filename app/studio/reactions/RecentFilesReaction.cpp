// The recent-files menu.
#include "reactions/RecentFilesReaction.h"

#include "reactions/OpenRecordingReaction.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace hv::studio {

RecentFilesReaction::RecentFilesReaction(QMenu* menu, widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(menu), menu_(menu), document_(document), reporter_(reporter) {
  connect(menu_, &QMenu::aboutToShow, this, &RecentFilesReaction::rebuild);
  rebuild();
}

void RecentFilesReaction::remember(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > 10) files.removeLast();
  settings.setValue("recentFiles", files);
}

void RecentFilesReaction::rebuild() {
  menu_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  for (const QString& file : files) {
    QAction* action = menu_->addAction(QFileInfo(file).fileName());
    action->setToolTip(file);
    connect(action, &QAction::triggered, this,
            [this, file] { OpenRecordingReaction::open(document_, reporter_, file); });
  }
  if (files.isEmpty()) menu_->addAction(tr("(none)"))->setEnabled(false);
}

}  // namespace hv::studio
