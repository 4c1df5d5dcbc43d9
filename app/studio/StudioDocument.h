// What the studio has open: the depth frame and where its hand is.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>

namespace hv::studio {

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // Opens a recording (HandView folder, folder of depth PNGs, or one PNG) at its first frame.
  // Throws hv::Error naming the file on failure; the previous document stays open then.
  void open(const QString& path);
  // Shows frame `index` of the open recording (clamped to its range); throws hv::Error for a bad frame.
  void showFrame(int index);
  int frameIndex() const { return frameIndex_; }
  int frameCount() const { return recording_ ? recording_->frameCount() : 0; }
  const RecordingSource* recording() const { return recording_.get(); }
  bool isOpen() const { return frame_.has_value(); }
  const DepthFrame& frame() const { return *frame_; }
  QString path() const { return path_; }
  // The automatically located hand centre (u, v, d), or nothing when no hand was found.
  const std::optional<Eigen::Vector3d>& handCentreUvd() const { return handCentreUvd_; }
  QString handStatus() const { return handStatus_; }
  double cubeMm() const { return cubeMm_; }

 signals:
  void opened();

 private:
  void locate();
  std::unique_ptr<RecordingSource> recording_;
  int frameIndex_ = 0;
  std::optional<DepthFrame> frame_;
  QString path_;
  std::optional<Eigen::Vector3d> handCentreUvd_;
  QString handStatus_;
  double cubeMm_ = 250;
};

}  // namespace hv::studio
