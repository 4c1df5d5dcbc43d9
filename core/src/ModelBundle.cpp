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

#include <fstream>
#include <set>
#include <sstream>
#include <torch/torch.h>

namespace hv {

ModelBundle::~ModelBundle() = default;

namespace {

constexpr const char* kFormat = "handview-model-bundle";
constexpr const char* kTeacherFile = "teacher.safetensors";
constexpr const char* kStudentFile = "student.safetensors";
constexpr const char* kCentreFile = "centre.safetensors";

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
  const JsonValue json = JsonValue::parse(readFile(manifestPath), who);
  static const std::set<std::string> known = {"format", "version", "name", "description", "joint_layout", "camera",
                                              "cube_mm", "backbone", "views", "networks", "random_weights", "source",
                                              "metrics"};
  for (const auto& [key, value] : json.asObject(who)) {
    if (!known.count(key)) throw Error(who + ": unknown field '" + key + "'");
  }
  if (json.at("format", who).asString(who + ": format") != kFormat) throw Error(who + ": not a HandView model bundle");
  if (json.at("version", who).asInteger(who + ": version") != 1) throw Error(who + ": unsupported bundle version");

  ModelBundleInfo info;
  info.name = json.at("name", who).asString(who + ": name");
  if (json.contains("description")) info.description = json.at("description", who).asString(who + ": description");
  info.jointLayout = json.at("joint_layout", who).asString(who + ": joint_layout");
  try {
    JointLayout::byName(info.jointLayout);
    info.camera = datasetFromName(json.at("camera", who).asString(who + ": camera"));
    info.backbone = json.at("backbone", who).asString(who + ": backbone");
    nn::backboneFromName(info.backbone);
  } catch (const Error& e) {
    throw Error(who + ": " + e.what());
  }
  const auto& cube = json.at("cube_mm", who).asArray(who + ": cube_mm");
  if (cube.size() != 3) throw Error(who + ": cube_mm must hold 3 numbers");
  for (int i = 0; i < 3; ++i) {
    info.cubeMm[i] = cube[i].asNumber(who + ": cube_mm");
    if (!(info.cubeMm[i] > 0)) throw Error(who + ": cube_mm must be positive");
  }
  info.views = static_cast<int>(json.at("views", who).asInteger(who + ": views"));
  if (info.views != 25) throw Error(who + ": views must be 25 (the official 5x5 grid), not " + std::to_string(info.views));
  const JsonValue& files = json.at("networks", who);
  const std::string teacherFile = files.at("teacher", who + ": networks").asString(who + ": networks.teacher");
  info.hasStudent = files.contains("student");
  if (json.contains("random_weights")) info.randomWeights = json.at("random_weights", who).asBool(who + ": random_weights");
  if (json.contains("source")) info.source = json.at("source", who);
  if (json.contains("metrics")) info.metrics = json.at("metrics", who);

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
    const std::string studentFile = files.at("student", who + ": networks").asString(who + ": networks.student");
    nn::loadModuleState(*n.student, SafetensorsFile::read(FileSystem::join(dir, studentFile)), "");
  }
  for (const auto& [key, value] : files.asObject(who + ": networks")) {
    if (key != "teacher" && key != "student" && key != "centre") throw Error(who + ": unknown network '" + key + "'");
  }
  if (files.contains("centre")) {
    const std::string centreFile = files.at("centre", who + ": networks").asString(who + ": networks.centre");
    bundle->centreRefiner_ = CentreRefiner::load(FileSystem::join(dir, centreFile));
  }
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
    SafetensorsFile::write(FileSystem::join(dir, kStudentFile), nn::moduleState(*networks_->student, ""), metadata, floatType);
  }

  JsonValue json;
  json["format"] = JsonValue(kFormat);
  json["version"] = JsonValue(1);
  json["name"] = JsonValue(info_.name);
  json["description"] = JsonValue(info_.description);
  json["joint_layout"] = JsonValue(info_.jointLayout);
  json["camera"] = JsonValue(datasetName(info_.camera));
  json["cube_mm"] = JsonValue(JsonValue::Array{JsonValue(info_.cubeMm.x()), JsonValue(info_.cubeMm.y()), JsonValue(info_.cubeMm.z())});
  json["backbone"] = JsonValue(info_.backbone);
  json["views"] = JsonValue(info_.views);
  JsonValue files;
  files["teacher"] = JsonValue(kTeacherFile);
  if (networks_->student) files["student"] = JsonValue(kStudentFile);
  if (centreRefiner_) {
    centreRefiner_->save(FileSystem::join(dir, kCentreFile), halfPrecision);
    files["centre"] = JsonValue(kCentreFile);
  }
  json["networks"] = files;
  json["random_weights"] = JsonValue(info_.randomWeights);
  if (!info_.source.isNull()) json["source"] = info_.source;
  if (!info_.metrics.isNull()) json["metrics"] = info_.metrics;
  AtomicFile::writeText(FileSystem::join(dir, "model.json"), json.dump(2) + "\n");
}

}  // namespace hv
