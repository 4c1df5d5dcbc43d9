// What ICVL and Hands2019 share: a label text listing one depth PNG per line with its joints. Subclasses
// parse their own line format; reading a frame (the image plus its joints) is done here.
#pragma once

#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace hv {

class LabelledImageRecording : public RecordingSource {
 public:
  std::string name() const override { return name_; }
  int frameCount() const override { return static_cast<int>(frames_.size()); }
  DepthFrame frame(int index) const override;

 protected:
  explicit LabelledImageRecording(std::string name) : name_(std::move(name)) {}
  // Reads `labelFile` line by line: each non-empty line must be an image name and `values` finite
  // numbers (errors name the file and the line); `add(image, numbers)` turns them into a frame, whose
  // joints must then lie in front of the camera (io::checkGroundTruth).
  void readLabels(const std::string& labelFile, size_t values, const std::string& what,
                  const std::function<void(const std::string&, const std::vector<double>&)>& add);
  struct Frame {
    std::string image;  // path
    Eigen::MatrixX3d xyzMm;
  };
  std::string name_;
  std::vector<Frame> frames_;
};

}  // namespace hv
