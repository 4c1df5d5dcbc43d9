// Scoring imported UVD results.
#include "hv/io/UvdResultScoring.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/io/UvdResultFile.h"

namespace hv {

MethodEvaluation UvdResultScoring::score(const std::string& path, const RecordingSource& recording) {
  const std::vector<Eigen::MatrixX3d> uvd = UvdResultFile::read(path);
  if (static_cast<int>(uvd.size()) != recording.frameCount()) {
    throw Error(path + ": " + std::to_string(uvd.size()) + " lines, the recording has " +
                std::to_string(recording.frameCount()) + " frames");
  }
  std::vector<Eigen::MatrixX3d> truth, predicted;
  for (int i = 0; i < recording.frameCount(); ++i) {
    const DepthFrame frame = recording.frame(i);
    if (!frame.groundTruthXyzMm) {
      throw Error(recording.name() + ": frame " + std::to_string(i) + " has no ground truth to compare with");
    }
    const Eigen::MatrixX3d& line = uvd[static_cast<size_t>(i)];
    if (line.rows() != frame.groundTruthXyzMm->rows()) {
      throw Error(path + ": " + std::to_string(line.rows()) + " joints per line, the ground truth has " +
                  std::to_string(frame.groundTruthXyzMm->rows()));
    }
    truth.push_back(*frame.groundTruthXyzMm);
    predicted.push_back(Evaluation::toXyz({line}, frame.intrinsics).front());
  }
  return Evaluation::evaluate(FileSystem::stem(path), truth, predicted);
}

}  // namespace hv
