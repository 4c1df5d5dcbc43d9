// The ICVL hand dataset: a label file (Testing/test_seq_1.txt, Training/labels.txt: one line per frame,
// "path u1 v1 d1 ... u16 v16 d16") and its 16-bit depth PNGs under Depth/ beside it. Ground truth is the
// UVD labels back-projected with the official camera (241.42, 241.42, 160, 120).
#pragma once

#include "hv/io/LabelledImageRecording.h"

namespace hv {

class IcvlRecording : public LabelledImageRecording {
 public:
  // `path`: a label file, or an ICVL folder (its Testing/test_seq_1.txt + test_seq_2.txt, the official
  // test set, or a labels.txt in it). Every label line is checked (48 finite numbers after the image
  // path); errors name the file and line. Missing images fail when their frame is read.
  explicit IcvlRecording(const std::string& path);
  static bool looksLikeIcvl(const std::string& path);

  CameraIntrinsics intrinsics() const override;
  std::string jointLayout() const override;
};

}  // namespace hv
