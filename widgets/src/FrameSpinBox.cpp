// The frame number box.
#include "hv/widgets/FrameSpinBox.h"

#include "hv/widgets/StudioDocument.h"

#include <algorithm>

namespace hv::widgets {

FrameSpinBox::FrameSpinBox(StudioDocument* document, QWidget* parent) : QSpinBox(parent), document_(document) {
  setObjectName("frameSpin");
  setPrefix(tr("frame "));
  setRange(1, 1);
  // Silent: a range that clamps the shown value must not move the recording that is being opened.
  connect(document_, &StudioDocument::recordingOpened, this, [this] {
    const QSignalBlocker quiet(this);
    setRange(1, std::max(1, document_->frameCount()));
  });
  connect(document_, &StudioDocument::frameChanged, this, [this](int index) {
    const QSignalBlocker quiet(this);
    setValue(index + 1);
  });
  connect(this, qOverload<int>(&QSpinBox::valueChanged), this, [this](int value) {
    if (document_->isOpen() && value - 1 != document_->frameIndex()) document_->goToFrame(value - 1);
  });
}

}  // namespace hv::widgets
