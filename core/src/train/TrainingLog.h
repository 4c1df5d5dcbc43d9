// Internal to hv_core: the trainer's CSV log, outDir/training_log.csv, one row per step.
#pragma once

#include "hv/core/Trainer.h"

#include <string>

namespace hv {

class TrainingLog {
 public:
  TrainingLog(std::string path, TrainingStage stage);

  // Appends the step's row (the header first when the file is new); held-out columns stay empty unless
  // the step evaluated.
  void append(const TrainingProgress& progress) const;
  // Keeps the header and the rows up to `lastStep`: a run killed after logging but before its checkpoint
  // leaves rows that the resumed run will write again.
  void trim(int lastStep) const;

  // A number as the log (and the checkpoints' metadata) write it: 6 significant digits, empty if not finite.
  static std::string number(double value);

 private:
  std::string path_;
  TrainingStage stage_;
};

}  // namespace hv
