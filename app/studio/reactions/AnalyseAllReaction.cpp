// Starting, cancelling and resuming the all-frames sweep.
#include "reactions/AnalyseAllReaction.h"

#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

#include <QAction>

namespace hv::studio {

AnalyseAllReaction::AnalyseAllReaction(QAction* action, widgets::StudioDocument* document) : QObject(action) {
  // While it runs the same action cancels it (the finished frames stay); run again, it does the rest.
  connect(action, &QAction::triggered, document, [document] {
    if (document->sweep()->running())
      document->cancelAnalyseAll();
    else
      document->analyseAllFrames();
  });
  connect(document, &widgets::StudioDocument::sweepChanged, action, [action, document] {
    action->setToolTip(document->sweep()->running() ? tr("Stop analysing (the analysed frames are kept)")
                                                    : tr("Analyse every frame not yet analysed"));
  });
}

}  // namespace hv::studio
