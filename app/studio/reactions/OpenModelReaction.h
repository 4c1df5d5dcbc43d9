// File › Open Model…: a model bundle folder (model.json and its weights).
#pragma once

#include <QObject>
#include <QString>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class StatusReporter;

class OpenModelReaction : public QObject {
  Q_OBJECT

 public:
  OpenModelReaction(QAction* action, widgets::StudioDocument* document, StatusReporter* reporter);
  // Loads the bundle in `directory`; on failure says why and keeps the current model.
  static bool open(widgets::StudioDocument* document, StatusReporter* reporter, const QString& directory);
};

}  // namespace hv::studio
