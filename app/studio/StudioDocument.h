// What the studio has open: the depth frame and where its hand is.
#pragma once

#include "hv/DepthFrame.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <optional>

namespace hv::studio {

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // Opens a 16-bit depth PNG (recordings of several frames arrive with the recordings work).
  // Throws hv::Error naming the file on failure; the previous document stays open then.
  void open(const QString& path);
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
  std::optional<DepthFrame> frame_;
  QString path_;
  std::optional<Eigen::Vector3d> handCentreUvd_;
  QString handStatus_;
  double cubeMm_ = 250;
};

}  // namespace hv::studio
