// Internal to hv_core: the trainer's safetensors files in outDir: checkpoint.safetensors (the trained
// networks' state, Adam's moments, the step) to resume from, and with keepBest best.safetensors.
#pragma once

#include "hv/core/Trainer.h"
#include "nn/Adam.h"
#include "nn/ModelNetworks.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hv {

class SafetensorsFile;

class TrainingCheckpoint {
 public:
  // The stage says which networks are trained: A2J and the teacher, or the student.
  TrainingCheckpoint(nn::ModelNetworks& networks, TrainingStage stage, std::string outDir);

  // The parameters this stage trains, by their checkpoint names.
  std::vector<std::pair<std::string, torch::Tensor>> trainedParameters() const;

  void save(int step, double elapsedS, const std::string& backbone, const nn::Adam& adam) const;
  // Loads outDir/checkpoint.safetensors, if there is one, into the trained networks and `adam` (its moments
  // moved to `device`), after checking it holds this stage of a model with this backbone. Gives the step
  // and the seconds trained so far; nothing when there is no checkpoint.
  std::optional<std::pair<int, double>> resume(nn::Adam& adam, const std::string& backbone,
                                               const c10::Device& device) const;

  void saveBest(int step, const HeldOutErrors& errors) const;
  // The best evaluation so far of a resumed run (step, errors), from best.safetensors; step -1 if none.
  std::pair<int, HeldOutErrors> readBest() const;
  // The best weights back into the trained networks.
  void loadBest() const;

 private:
  std::vector<std::pair<std::string, torch::Tensor>> trainedStateOnHost() const;
  void loadTrainedState(const SafetensorsFile& file) const;
  std::string checkpointPath() const;
  std::string bestPath() const;

  nn::ModelNetworks& nets_;
  TrainingStage stage_;
  std::string outDir_;
};

}  // namespace hv
