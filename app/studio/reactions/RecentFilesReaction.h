// File › Open Recent: the recent recordings kept in QSettings, newest first.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class RecentFilesReaction : public QObject {
  Q_OBJECT

 public:
  RecentFilesReaction(QMenu* menu, widgets::StudioDocument* document, StatusReporter* reporter);
  static void remember(const QString& path);
  // The recent recordings, newest first, each once, by its canonical path.
  static QStringList files();
  static QString canonical(const QString& path);

 private:
  void rebuild();
  QMenu* menu_;
  widgets::StudioDocument* document_;
  StatusReporter* reporter_;
};

}  // namespace hv::studio
