// Model bundles: model.json + safetensors, validated strictly on load.
#include "hv/core/ModelBundle.h"

#include "SafetensorsFile.h"
#include "hv/core/AtomicFile.h"
#include "hv/core/CentreRefiner.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "nn/ModelNetworks.h"
#include "nn/ModuleWeights.h"

#include <torch/torch.h>
#include <fstream>
#include <set>
#include <sstream>

namespace hv {

ModelBundle::~ModelBundle() = default;

namespace {

constexpr const char* kFormat = "handview-model-bundle";
constexpr const char* kTeacherFile = "teacher.safetensors";
constexpr const char* kStudentFile = "student.safetensors";
constexpr const char* kCentreFile = "centre.safetensors";
constexpr double kMaxCubeMm = 2000.0;

std::unique_ptr<nn::ModelNetworks> makeNetworks(const ModelBundleInfo& info, int joints) {
  auto networks = std::make_unique<nn::ModelNetworks>();
  networks->a2j = nn::A2J(joints, nn::backboneFromName(info.backbone));
  networks->teacher = nn::TeacherConfidenceNet();
  if (info.hasStudent) networks->student = nn::StudentConfidenceNet(info.views);
  networks->a2j->eval();
  networks->teacher->eval();
  if (networks->student) networks->student->eval();
  return networks;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": missing or unreadable");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

ModelBundle::ParameterCounts ModelBundle::parameterCounts() const {
  auto count = [](const torch::nn::Module& m) {
    std::int64_t n = 0;
    for (const auto& p : m.parameters()) n += p.numel();
    return n;
  };
  ParameterCounts c;
  c.a2j = count(*networks_->a2j);
  c.teacher = count(*networks_->teacher);
  if (networks_->student) c.student = count(*networks_->student);
  return c;
}

int ModelBundle::jointCount() const { return JointLayout::byName(info_.jointLayout).jointCount(); }

void ModelBundle::checkLayout(const std::string& layoutName, const std::string& what) const {
  if (layoutName.empty() || layoutName == info_.jointLayout) return;
  const int theirs = JointLayout::byName(layoutName).jointCount();
  throw Error(what + ": its joints are " + layoutName + " (" + std::to_string(theirs) + " joints), the model '" +
              info_.name + "' predicts " + info_.jointLayout + " (" + std::to_string(jointCount()) + " joints)");
}

std::shared_ptr<ModelBundle> ModelBundle::createRandom(ModelBundleInfo info, std::uint64_t seed) {
  torch::manual_seed(seed);
  info.randomWeights = true;
  std::shared_ptr<ModelBundle> bundle(new ModelBundle());
  bundle->info_ = std::move(info);
  bundle->networks_ = makeNetworks(bundle->info_, JointLayout::byName(bundle->info_.jointLayout).jointCount());
  return bundle;
}

void ModelBundle::setInfo(const ModelBundleInfo& info) {
  if (info.jointLayout != info_.jointLayout || info.backbone != info_.backbone || info.views != info_.views ||
      info.hasStudent != info_.hasStudent) {
    throw Error("a bundle's joint layout, backbone, views and student are fixed by its networks");
  }
  info_ = info;
}

void ModelBundle::addRandomStudent(std::uint64_t seed) {
  if (networks_->student) return;
  torch::manual_seed(seed);
  networks_->student = nn::StudentConfidenceNet(info_.views);
  networks_->student->eval();
  info_.hasStudent = true;
}

std::shared_ptr<ModelBundle> ModelBundle::load(const std::string& directory) {
  const std::string& dir = directory;
  const std::string manifestPath = FileSystem::join(dir, "model.json");
  const std::string& who = manifestPath;
  const Json json = parseJson(readFile(manifestPath), who);
  if (!json.is_object()) throw Error(who + ": must be a JSON object");
  static const std::set<std::string> known = {"format",         "version", "name",     "description", "joint_layout",
                                              "camera",         "cube_mm", "backbone", "views",       "networks",
                                              "random_weights", "source",  "metrics"};
  for (const auto& [key, value] : json.items()) {
    if (!known.count(key)) throw Error(who + ": unknown field '" + key + "'");
  }
  ModelBundleInfo info;
  std::string camera, teacherFile, studentFile, centreFile;
  readJson(who, [&] {
    if (jsonField<std::string>(json, "format") != kFormat) throw Error(who + ": not a HandView model bundle");
    if (jsonField<std::int64_t>(json, "version") != 1) throw Error(who + ": unsupported bundle version");
    info.name = jsonField<std::string>(json, "name");
    info.description = jsonField(json, "description", std::string());
    info.jointLayout = jsonField<std::string>(json, "joint_layout");
    camera = jsonField<std::string>(json, "camera");
    info.backbone = jsonField<std::string>(json, "backbone");
    const std::vector<double> cube = jsonField<std::vector<double>>(json, "cube_mm");
    if (cube.size() != 3) throw Error(who + ": cube_mm must hold 3 numbers");
    for (int i = 0; i < 3; ++i) info.cubeMm[i] = cube[i];
    info.views = static_cast<int>(jsonField<std::int64_t>(json, "views"));
    const Json& files = json.at("networks");
    teacherFile = jsonField<std::string>(files, "teacher");
    info.hasStudent = files.contains("student");
    if (info.hasStudent) studentFile = jsonField<std::string>(files, "student");
    for (const auto& item : files.items()) {
      if (item.key() != "teacher" && item.key() != "student" && item.key() != "centre") {
        throw Error(who + ": unknown network '" + item.key() + "'");
      }
    }
    if (files.contains("centre")) centreFile = jsonField<std::string>(files, "centre");
    info.randomWeights = jsonField(json, "random_weights", false);
  });
  try {
    JointLayout::byName(info.jointLayout);
    info.camera = datasetFromName(camera);
    nn::backboneFromName(info.backbone);
  } catch (const Error& e) {
    throw Error(who + ": " + e.what());
  }
  for (int i = 0; i < 3; ++i) {
    if (!(info.cubeMm[i] > 0)) throw Error(who + ": cube_mm must be positive");
    if (info.cubeMm[i] > kMaxCubeMm) {
      throw Error(who + ": cube_mm " + std::to_string(info.cubeMm[i]) + " is no hand's (at most " +
                  std::to_string(static_cast<int>(kMaxCubeMm)) + " mm)");
    }
  }
  if (info.views != 25)
    throw Error(who + ": views must be 25 (the official 5x5 grid), not " + std::to_string(info.views));
  if (json.contains("source")) info.source = json.at("source");
  if (json.contains("metrics")) info.metrics = json.at("metrics");

  std::shared_ptr<ModelBundle> bundle(new ModelBundle());
  bundle->info_ = info;
  bundle->directory_ = directory;
  bundle->networks_ = makeNetworks(info, JointLayout::byName(info.jointLayout).jointCount());
  nn::ModelNetworks& n = *bundle->networks_;
  const SafetensorsFile teacher = SafetensorsFile::read(FileSystem::join(dir, teacherFile));
  nn::loadModuleState(*n.a2j, teacher, nn::ModelNetworks::kA2JPrefix);
  nn::loadModuleState(*n.teacher, teacher, nn::ModelNetworks::kTeacherPrefix);
  for (const auto& [name, tensor] : teacher.tensors()) {
    if (name.rfind(nn::ModelNetworks::kA2JPrefix, 0) != 0 && name.rfind(nn::ModelNetworks::kTeacherPrefix, 0) != 0) {
      throw Error(teacher.path() + ": unexpected tensor '" + name + "'");
    }
  }
  if (info.hasStudent) {
    nn::loadModuleState(*n.student, SafetensorsFile::read(FileSystem::join(dir, studentFile)), "");
  }
  if (!centreFile.empty()) bundle->centreRefiner_ = CentreRefiner::load(FileSystem::join(dir, centreFile));
  return bundle;
}

void ModelBundle::save(const std::string& directory, bool halfPrecision) const {
  const std::string& dir = directory;
  FileSystem::makeDirectories(dir);
  const at::ScalarType floatType = halfPrecision ? at::kHalf : at::kFloat;
  std::map<std::string, std::string> metadata = {{"producer", "HandView"}, {"name", info_.name}};
  auto teacher = nn::moduleState(*networks_->a2j, nn::ModelNetworks::kA2JPrefix);
  const auto conf = nn::moduleState(*networks_->teacher, nn::ModelNetworks::kTeacherPrefix);
  teacher.insert(teacher.end(), conf.begin(), conf.end());
  SafetensorsFile::write(FileSystem::join(dir, kTeacherFile), teacher, metadata, floatType);
  if (networks_->student) {
    SafetensorsFile::write(FileSystem::join(dir, kStudentFile), nn::moduleState(*networks_->student, ""), metadata,
                           floatType);
  }

  Json networks = {{"teacher", kTeacherFile}};
  if (networks_->student) networks["student"] = kStudentFile;
  if (centreRefiner_) {
    centreRefiner_->save(FileSystem::join(dir, kCentreFile), halfPrecision);
    networks["centre"] = kCentreFile;
  }
  Json json = {{"format", kFormat},
               {"version", 1},
               {"name", info_.name},
               {"description", info_.description},
               {"joint_layout", info_.jointLayout},
               {"camera", datasetName(info_.camera)},
               {"cube_mm", {info_.cubeMm.x(), info_.cubeMm.y(), info_.cubeMm.z()}},
               {"backbone", info_.backbone},
               {"views", info_.views},
               {"networks", networks},
               {"random_weights", info_.randomWeights}};
  if (!info_.source.is_null()) json["source"] = info_.source;
  if (!info_.metrics.is_null()) json["metrics"] = info_.metrics;
  AtomicFile::writeText(FileSystem::join(dir, "model.json"), json.dump(2) + "\n");
}

}  // namespace hv
