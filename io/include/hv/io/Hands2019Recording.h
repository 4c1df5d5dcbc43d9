// Hands2019 Task 1 / BigHand: an annotation text (training_joint_annotation.txt: one line per frame,
// "image_name x1 y1 z1 ... x21 y21 z21", camera frame, mm) and its 16-bit depth PNGs in a folder beside it
// (training_images/ or images/). Joints stay in the file order (the hands2019 layout); the camera is the
// challenge's (475.07, 475.07, 315.94, 245.29).
#pragma once

#include "hv/io/LabelledImageRecording.h"

namespace hv {

class Hands2019Recording : public LabelledImageRecording {
 public:
  // `path`: the annotation file or the folder holding it; errors name the file and the line.
  explicit Hands2019Recording(const std::string& path);
  static bool looksLikeHands2019(const std::string& path);

  CameraIntrinsics intrinsics() const override;
  std::string jointLayout() const override;
};

}  // namespace hv
