#include "hv/io/LabelledImageRecording.h"

#include "GroundTruthCheck.h"
#include "hv/core/Error.h"
#include "hv/io/DepthImageFile.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hv {

void LabelledImageRecording::readLabels(
    const std::string& labelFile, size_t count, const std::string& what,
    const std::function<void(const std::string&, const std::vector<double>&)>& add) {
  std::ifstream in(labelFile);
  if (!in) throw Error(labelFile + ": missing or unreadable");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::string image;
    fields >> image;
    std::vector<double> values;
    for (std::string token; fields >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) {
        throw Error(labelFile + ": line " + std::to_string(number) + ": '" + token + "' is not a finite number");
      }
      values.push_back(v);
    }
    if (values.size() != count) {
      throw Error(labelFile + ": line " + std::to_string(number) + ": " + std::to_string(values.size()) +
                  " values after the image name, " + what + " = " + std::to_string(count));
    }
    add(image, values);
    io::checkGroundTruth(frames_.back().xyzMm, labelFile + ": line " + std::to_string(number) + " (" + image + ")");
  }
}

DepthFrame LabelledImageRecording::frame(int index) const {
  if (index < 0 || index >= frameCount()) {
    throw Error(name_ + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  const Frame& f = frames_[static_cast<size_t>(index)];
  DepthFrame d = DepthImageFile::read(f.image, intrinsics());
  d.groundTruthXyzMm = f.xyzMm;
  d.layoutName = jointLayout();
  return d;
}

}  // namespace hv
