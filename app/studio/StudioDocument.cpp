// Opening a depth image and locating its hand.
#include "StudioDocument.h"

#include "hv/DepthImageFile.h"
#include "hv/Error.h"
#include "hv/HandLocator.h"

namespace hv::studio {

void StudioDocument::open(const QString& path) {
  const std::string file = path.toStdString();
  DepthFrame frame = DepthImageFile::read(file);
  HandLocator::Options options;
  options.cubeMm = cubeMm_;
  try {
    handCentreUvd_ = HandLocator(options).locate(frame);
    handStatus_ = tr("hand at u %1, v %2, %3 mm")
                      .arg(handCentreUvd_->x(), 0, 'f', 1)
                      .arg(handCentreUvd_->y(), 0, 'f', 1)
                      .arg(handCentreUvd_->z(), 0, 'f', 0);
  } catch (const Error& e) {
    handCentreUvd_.reset();
    handStatus_ = QString::fromStdString(e.what());
  }
  frame_ = std::move(frame);
  path_ = path;
  emit opened();
}

}  // namespace hv::studio
