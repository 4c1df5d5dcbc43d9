// Starting the all-frames sweep.
#include "reactions/AnalyseAllReaction.h"

#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

AnalyseAllReaction::AnalyseAllReaction(QAction* action, widgets::StudioDocument* document) : QObject(action) {
  connect(action, &QAction::triggered, document, &widgets::StudioDocument::analyseAllFrames);
}

}  // namespace hv::studio
