// Opening a depth image and locating its hand.
#include "StudioDocument.h"

#include "hv/core/Error.h"
#include "hv/core/HandLocator.h"

#include <algorithm>

namespace hv::studio {

void StudioDocument::open(const QString& path) {
  std::unique_ptr<RecordingSource> recording = openRecording(path.toStdString());
  DepthFrame first = recording->frame(0);
  recording_ = std::move(recording);
  frame_ = std::move(first);
  frameIndex_ = 0;
  path_ = path;
  locate();
  emit opened();
}

void StudioDocument::showFrame(int index) {
  if (!recording_) return;
  index = std::clamp(index, 0, recording_->frameCount() - 1);
  frame_ = recording_->frame(index);
  frameIndex_ = index;
  locate();
  emit opened();
}

void StudioDocument::locate() {
  const DepthFrame& frame = *frame_;
  HandLocator::Options options;
  options.cubeMm = cubeMm_;
  try {
    handCentreUvd_ = HandLocator(options).find(frame);
    handStatus_ = tr("hand at u %1, v %2, %3 mm")
                      .arg(handCentreUvd_->x(), 0, 'f', 1)
                      .arg(handCentreUvd_->y(), 0, 'f', 1)
                      .arg(handCentreUvd_->z(), 0, 'f', 0);
  } catch (const Error& e) {
    handCentreUvd_.reset();
    handStatus_ = QString::fromStdString(e.what());
  }
}

}  // namespace hv::studio
