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

QString RecentFilesReaction::canonical(const QString& path) {
  // resources/demo, ./resources/demo/, a symbolic link to it: one recording, one entry.
  const QFileInfo info(path);
  const QString canonical = info.canonicalFilePath();
  return canonical.isEmpty() ? info.absoluteFilePath() : canonical;
}

void RecentFilesReaction::remember(const QString& path) {
  QSettings settings;
  const QString file = canonical(path);
  QStringList files;
  files << file;
  for (const QString& f : settings.value("recentFiles").toStringList()) {
    const QString c = canonical(f);
    if (!files.contains(c)) files << c;  // lists saved by older studios may hold one recording twice
  }
  while (files.size() > 10) files.removeLast();
  settings.setValue("recentFiles", files);
}

QStringList RecentFilesReaction::files() {
  QStringList out;
  for (const QString& f : QSettings().value("recentFiles").toStringList()) {
    const QString c = canonical(f);
    if (!out.contains(c)) out << c;
  }
  return out;
}

void RecentFilesReaction::rebuild() {
  menu_->clear();
  const QStringList files = RecentFilesReaction::files();
  for (const QString& file : files) {
    QAction* action = menu_->addAction(QFileInfo(file).fileName());
    action->setToolTip(file);
    connect(action, &QAction::triggered, this,
            [this, file] { OpenRecordingReaction::open(document_, reporter_, file); });
  }
  if (files.isEmpty()) menu_->addAction(tr("(none)"))->setEnabled(false);
}

}  // namespace hv::studio
