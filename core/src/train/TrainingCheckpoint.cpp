// The trainer's checkpoints and best weights.
#include "train/TrainingCheckpoint.h"

#include "SafetensorsFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "nn/ModuleWeights.h"
#include "train/TrainingLog.h"

#include <torch/torch.h>
#include <map>
#include <sstream>

namespace hv {

namespace {

constexpr const char* kCheckpointFile = "checkpoint.safetensors";
constexpr const char* kBestFile = "best.safetensors";

std::vector<std::pair<std::string, torch::Tensor>> parametersOf(const torch::nn::Module& module,
                                                                const std::string& prefix) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& item : module.named_parameters(true)) out.emplace_back(prefix + item.key(), item.value());
  return out;
}

// A metadata entry that `file` (at `path`) must have to be `what`.
std::string metadataValue(const SafetensorsFile& file, const std::string& key, const std::string& path,
                          const std::string& what) {
  const auto it = file.metadata().find(key);
  if (it == file.metadata().end()) throw Error(path + ": not " + what + " (no '" + key + "')");
  return it->second;
}

}  // namespace

TrainingCheckpoint::TrainingCheckpoint(nn::ModelNetworks& networks, TrainingStage stage, std::string outDir)
    : nets_(networks), stage_(stage), outDir_(std::move(outDir)) {}

std::string TrainingCheckpoint::checkpointPath() const { return FileSystem::join(outDir_, kCheckpointFile); }
std::string TrainingCheckpoint::bestPath() const { return FileSystem::join(outDir_, kBestFile); }

std::vector<std::pair<std::string, torch::Tensor>> TrainingCheckpoint::trainedParameters() const {
  if (stage_ == TrainingStage::Student) return parametersOf(*nets_.student, "student.");
  auto params = parametersOf(*nets_.a2j, nn::ModelNetworks::kA2JPrefix);
  for (auto& p : parametersOf(*nets_.teacher, nn::ModelNetworks::kTeacherPrefix)) params.push_back(std::move(p));
  return params;
}

// The trained networks' state as checkpoints and best.safetensors store it.
std::vector<std::pair<std::string, torch::Tensor>> TrainingCheckpoint::trainedStateOnHost() const {
  std::vector<std::pair<std::string, torch::Tensor>> state;
  if (stage_ == TrainingStage::Student) {
    state = nn::moduleState(*nets_.student, "student.");
  } else {
    state = nn::moduleState(*nets_.a2j, nn::ModelNetworks::kA2JPrefix);
    for (auto& t : nn::moduleState(*nets_.teacher, nn::ModelNetworks::kTeacherPrefix)) state.push_back(std::move(t));
  }
  for (auto& t : state) t.second = t.second.to(torch::kCPU);
  return state;
}

// Loads what trainedStateOnHost() wrote into the networks this stage trains.
void TrainingCheckpoint::loadTrainedState(const SafetensorsFile& file) const {
  if (stage_ == TrainingStage::Teacher) {
    nn::loadModuleState(*nets_.a2j, file, nn::ModelNetworks::kA2JPrefix);
    nn::loadModuleState(*nets_.teacher, file, nn::ModelNetworks::kTeacherPrefix);
  } else {
    nn::loadModuleState(*nets_.student, file, "student.");
  }
}

void TrainingCheckpoint::save(int step, double elapsedS, const std::string& backbone, const nn::Adam& adam) const {
  auto tensors = trainedStateOnHost();
  for (auto& t : adam.state()) tensors.push_back(std::move(t));
  const std::map<std::string, std::string> metadata = {
      {"format", "handview-training-checkpoint"},
      {"stage", trainingStageName(stage_)},
      {"step", std::to_string(step)},
      {"backbone", backbone},
      {"elapsed_s", TrainingLog::number(elapsedS)},
  };
  SafetensorsFile::write(checkpointPath(), tensors, metadata, torch::kFloat);
}

std::optional<std::pair<int, double>> TrainingCheckpoint::resume(nn::Adam& adam, const std::string& backbone,
                                                                 const c10::Device& device) const {
  const std::string path = checkpointPath();
  if (!FileSystem::isFile(path)) return std::nullopt;
  const SafetensorsFile file = SafetensorsFile::read(path);
  auto meta = [&](const std::string& key) { return metadataValue(file, key, path, "a HandView training checkpoint"); };
  if (meta("format") != "handview-training-checkpoint") throw Error(path + ": not a HandView training checkpoint");
  if (meta("stage") != trainingStageName(stage_)) {
    throw Error(path + ": holds the " + meta("stage") + " stage, but this run trains the " + trainingStageName(stage_));
  }
  if (meta("backbone") != backbone) {
    throw Error(path + ": was trained with a " + meta("backbone") + " backbone, this model has " + backbone);
  }
  loadTrainedState(file);
  std::vector<std::pair<std::string, torch::Tensor>> adamState;
  for (const auto& [name, t] : file.tensors()) {
    if (name.rfind("adam.", 0) == 0) adamState.emplace_back(name, t.to(device));
  }
  const int step = std::stoi(meta("step"));
  const double elapsedS = std::stod(meta("elapsed_s").empty() ? "0" : meta("elapsed_s"));
  adam.loadState(adamState, step, path);
  return std::make_pair(step, elapsedS);
}

void TrainingCheckpoint::saveBest(int step, const HeldOutErrors& h) const {
  auto exact = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  SafetensorsFile::write(bestPath(), trainedStateOnHost(),
                         {{"format", "handview-best-weights"},
                          {"stage", trainingStageName(stage_)},
                          {"step", std::to_string(step)},
                          {"heldout_frames", std::to_string(h.frames)},
                          {"select_mm", exact(h.selectMm)},
                          {"light_mm", exact(h.lightMm)},
                          {"centre_mm", exact(h.centreMm)},
                          {"uniform_mm", exact(h.uniformMm)}},
                         torch::kFloat);
}

std::pair<int, HeldOutErrors> TrainingCheckpoint::readBest() const {
  if (!FileSystem::isFile(bestPath())) return {-1, {}};
  const SafetensorsFile file = SafetensorsFile::read(bestPath());
  auto get = [&](const char* key) { return metadataValue(file, key, bestPath(), "HandView's best weights"); };
  if (get("format") != "handview-best-weights" || get("stage") != trainingStageName(stage_)) {
    throw Error(bestPath() + ": holds other weights than this run's " + trainingStageName(stage_) + " stage");
  }
  HeldOutErrors h;
  h.frames = std::stoi(get("heldout_frames"));
  h.selectMm = std::stod(get("select_mm"));
  h.lightMm = std::stod(get("light_mm"));
  h.centreMm = std::stod(get("centre_mm"));
  h.uniformMm = std::stod(get("uniform_mm"));
  return {std::stoi(get("step")), h};
}

void TrainingCheckpoint::loadBest() const { loadTrainedState(SafetensorsFile::read(bestPath())); }

}  // namespace hv
