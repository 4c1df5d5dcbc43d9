// The sweep's progress text.
#include "hv/widgets/SweepStatusLabel.h"

#include "hv/widgets/RecordingSweep.h"
#include "hv/widgets/StudioDocument.h"

namespace hv::widgets {

SweepStatusLabel::SweepStatusLabel(StudioDocument* document, QWidget* parent) : QLabel(parent), document_(document) {
  setObjectName("sweepStatus");
  connect(document_, &StudioDocument::sweepChanged, this, &SweepStatusLabel::refresh);
}

void SweepStatusLabel::refresh() {
  const RecordingSweep* sweep = document_->sweep();
  if (sweep->total() == 0)
    clear();
  else if (sweep->running())
    setText(sweep->done() == 0 ? tr("starting\u2026") : tr("%1/%2").arg(sweep->done()).arg(sweep->total()));
  else
    setText(tr("%1 analysed").arg(sweep->done()));
}

}  // namespace hv::widgets
