// handview: the command line (forms follow shared/design/cli.md; subcommands arrive with their issues).
#include "hv/DepthImageFile.h"
#include "hv/Error.h"
#include "hv/Json.h"
#include "hv/ModelBundle.h"
#include "hv/Version.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

namespace {

namespace fs = std::filesystem;

// `handview info PATH`: what a model bundle or a depth image holds, loaded fully and strictly.
int info(const std::string& path, bool json) {
  hv::JsonValue out;
  if (fs::is_directory(path) && fs::exists(fs::path(path) / "model.json")) {
    const auto bundle = hv::ModelBundle::load(path);
    const hv::ModelBundleInfo& i = bundle->info();
    const auto counts = bundle->parameterCounts();
    out["kind"] = hv::JsonValue("model bundle");
    out["name"] = hv::JsonValue(i.name);
    out["joint_layout"] = hv::JsonValue(i.jointLayout);
    out["joints"] = hv::JsonValue(bundle->jointCount());
    out["camera"] = hv::JsonValue(hv::datasetName(i.camera));
    out["cube_mm"] = hv::JsonValue(hv::JsonValue::Array{hv::JsonValue(i.cubeMm.x()), hv::JsonValue(i.cubeMm.y()),
                                                        hv::JsonValue(i.cubeMm.z())});
    out["backbone"] = hv::JsonValue(i.backbone);
    out["views"] = hv::JsonValue(i.views);
    out["student"] = hv::JsonValue(i.hasStudent);
    out["random_weights"] = hv::JsonValue(i.randomWeights);
    out["parameters"]["a2j"] = hv::JsonValue(counts.a2j);
    out["parameters"]["teacher"] = hv::JsonValue(counts.teacher);
    out["parameters"]["student"] = hv::JsonValue(counts.student);
    if (!i.source.isNull()) out["source"] = i.source;
    if (!i.metrics.isNull()) out["metrics"] = i.metrics;
    if (!json) {
      std::cout << "model bundle " << i.name << (i.randomWeights ? " (RANDOM, UNTRAINED WEIGHTS)" : "") << "\n"
                << "  joints      " << i.jointLayout << " (" << bundle->jointCount() << ")\n"
                << "  camera      " << hv::datasetName(i.camera) << ", cube " << i.cubeMm.x() << " mm\n"
                << "  A2J         " << i.backbone << ", " << counts.a2j << " parameters\n"
                << "  teacher     " << counts.teacher << " parameters\n"
                << "  student     " << (i.hasStudent ? std::to_string(counts.student) + " parameters" : "none") << "\n";
      if (!i.source.isNull()) std::cout << "  source      " << i.source.dump() << "\n";
      if (!i.metrics.isNull()) std::cout << "  metrics     " << i.metrics.dump() << "\n";
      return 0;
    }
  } else if (fs::is_regular_file(path) && fs::path(path).extension() == ".png") {
    const hv::DepthFrame frame = hv::DepthImageFile::read(path, hv::DepthImageFile::guessIntrinsics(path));
    int measured = 0;
    float nearest = 0, farthest = 0;
    for (float d : frame.depthMm) {
      if (d <= 0) continue;
      nearest = measured ? std::min(nearest, d) : d;
      farthest = measured ? std::max(farthest, d) : d;
      ++measured;
    }
    out["kind"] = hv::JsonValue("depth image");
    out["width"] = hv::JsonValue(frame.width());
    out["height"] = hv::JsonValue(frame.height());
    out["measured_pixels"] = hv::JsonValue(measured);
    out["depth_range_mm"] = hv::JsonValue(hv::JsonValue::Array{hv::JsonValue(double(nearest)), hv::JsonValue(double(farthest))});
    if (!json) {
      std::cout << "depth image " << frame.name << ": " << frame.width() << "x" << frame.height() << ", " << measured
                << " measured pixels, " << nearest << "-" << farthest << " mm\n";
      return 0;
    }
  } else {
    throw hv::Error(path + ": neither a model bundle (a folder with model.json) nor a depth image (.png)");
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"handview: 3D hand pose from depth images with virtual view selection.\n"
               "Examples:\n"
               "  handview --version\n"
               "  handview info models/official-nyu      # what a model bundle holds\n"
               "  handview info frame.png --json",
               "handview"};
  bool version = false;
  app.add_flag("--version", version, "Print the versions of HandView and its libraries");
  app.require_subcommand(0, 1);

  CLI::App* infoCommand = app.add_subcommand("info", "What a model bundle or depth image holds (loads it strictly)");
  infoCommand->footer("Example:\n  handview info models/official-nyu --json");
  std::string infoPath;
  bool infoJson = false;
  infoCommand->add_option("PATH", infoPath, "A model bundle folder or a depth image")->required();
  infoCommand->add_flag("--json", infoJson, "Print one JSON document");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2 (cli.md)
  }
  try {
    if (version) {
      std::cout << "handview " << hv::handViewVersion() << " (LibTorch " << hv::torchVersion() << ", CUDA kernels "
                << (hv::builtWithCuda() ? "built" : "not built") << ")\n";
      return 0;
    }
    if (*infoCommand) return info(infoPath, infoJson);
  } catch (const hv::Error& e) {
    std::cerr << "handview: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "handview: " << e.what() << "\n";
    return 1;
  }
  std::cout << app.help();
  return 0;
}
