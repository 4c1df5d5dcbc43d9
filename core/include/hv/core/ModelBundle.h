// A model bundle: a folder with model.json and the safetensors weights of A2J, the teacher and the student.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Json.h"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

namespace hv {

namespace nn {
struct ModelNetworks;
}
class CentreRefiner;  // hv/core/CentreRefiner.h

struct ModelBundleInfo {
  std::string name = "untitled";
  std::string description;
  std::string jointLayout = "nyu14";  // a JointLayout name
  Dataset camera = Dataset::Nyu;      // the camera preset it was trained for
  Eigen::Vector3d cubeMm{280, 280, 280};
  std::string backbone = "resnet50";  // A2J backbone: resnet18, resnet34 or resnet50
  int views = 25;                     // the candidate views (the 25-grid)
  bool hasStudent = true;
  bool randomWeights = false;  // untrained weights: the studio says so plainly
  Json source;                 // where the weights came from (converter, trainer, ...)
  Json metrics;                // measured test metrics
};

class ModelBundle {
 public:
  ~ModelBundle();

  // Loads and validates DIR/model.json and its weight files; any problem is an hv::Error naming the file.
  static std::shared_ptr<ModelBundle> load(const std::string& directory);
  // Untrained networks (ImageNet-free default initialisation) for tests and for a GUI without models.
  static std::shared_ptr<ModelBundle> createRandom(ModelBundleInfo info, std::uint64_t seed);
  // Writes model.json, teacher.safetensors (official MultiviewA2J keys) and student.safetensors (ConfNet keys).
  void save(const std::string& directory, bool halfPrecision = true) const;

  const ModelBundleInfo& info() const { return info_; }
  // The trainer's record of what the weights now are (source, metrics, no longer random). The networks
  // stay as they are, so the layout, backbone and views must not change: hv::Error if they do.
  void setInfo(const ModelBundleInfo& info);
  // Gives a bundle without a student (a teacher-stage result) a freshly initialised one to distill.
  void addRandomStudent(std::uint64_t seed);
  const std::string& directory() const { return directory_; }
  int jointCount() const;
  // Throws hv::Error naming `what` when a recording's joint layout does not match the model's.
  void checkLayout(const std::string& layoutName, const std::string& what) const;

  struct ParameterCounts {
    std::int64_t a2j = 0, teacher = 0, student = 0;
  };
  ParameterCounts parameterCounts() const;

  // The torch modules (nn/ModelNetworks.h, internal to hv_core). A pipeline moves them to its device and
  // lays them out, a trainer trains them: both take the bundle non-const.
  const nn::ModelNetworks& networks() const { return *networks_; }
  nn::ModelNetworks& networks() { return *networks_; }

  // The learned refinement of the automatic hand centre (model.json: networks.centre), or null: a bundle
  // without one leaves the automatic locator to HandLocator's depth rule alone.
  const std::shared_ptr<const CentreRefiner>& centreRefiner() const { return centreRefiner_; }
  // The trainer's centre stage: save() then writes it too.
  void setCentreRefiner(std::shared_ptr<const CentreRefiner> refiner) { centreRefiner_ = std::move(refiner); }

 private:
  ModelBundle() = default;
  ModelBundleInfo info_;
  std::string directory_;
  std::unique_ptr<nn::ModelNetworks> networks_;
  std::shared_ptr<const CentreRefiner> centreRefiner_;
};

}  // namespace hv
