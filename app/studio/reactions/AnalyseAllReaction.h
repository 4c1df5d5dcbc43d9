// Timeline › Analyse All: every frame in the background, for the error strip and the metrics.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class StudioDocument;
}

namespace hv::studio {

class AnalyseAllReaction : public QObject {
  Q_OBJECT

 public:
  AnalyseAllReaction(QAction* action, widgets::StudioDocument* document);
};

}  // namespace hv::studio
