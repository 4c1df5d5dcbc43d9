// The trainer's CSV log.
#include "train/TrainingLog.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace hv {

namespace {
constexpr const char* kLogHeader =
    "step,stage,learning_rate,loss,loss_a2j,loss_joint,frames_per_s,elapsed_s,heldout_frames,heldout_select_mm,"
    "heldout_light_mm,heldout_centre_mm,heldout_uniform_mm";
}

TrainingLog::TrainingLog(std::string path, TrainingStage stage) : path_(std::move(path)), stage_(stage) {}

std::string TrainingLog::number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void TrainingLog::trim(int lastStep) const {
  std::ifstream in(path_);
  if (!in) return;
  std::ostringstream kept;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("step,", 0) == 0) {
      kept << line << "\n";
    } else if (!line.empty() && std::stoi(line.substr(0, line.find(','))) <= lastStep) {
      kept << line << "\n";
    }
  }
  in.close();
  AtomicFile::writeText(path_, kept.str());
}

void TrainingLog::append(const TrainingProgress& p) const {
  const bool fresh = !FileSystem::isFile(path_);
  std::ofstream out(path_, std::ios::app);
  if (!out) throw Error(path_ + ": cannot be written");
  if (fresh) out << kLogHeader << "\n";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const HeldOutErrors& h = p.heldOut;
  out << p.step << "," << trainingStageName(stage_) << "," << number(p.learningRate) << "," << number(p.loss) << ","
      << number(p.lossA2J) << "," << number(p.lossJoint) << "," << number(p.framesPerS) << "," << number(p.elapsedS)
      << "," << (p.evaluated ? std::to_string(h.frames) : "") << "," << number(p.evaluated ? h.selectMm : nan) << ","
      << number(p.evaluated ? h.lightMm : nan) << "," << number(p.evaluated ? h.centreMm : nan) << ","
      << number(p.evaluated ? h.uniformMm : nan) << "\n";
}

}  // namespace hv
