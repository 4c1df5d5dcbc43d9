// handview: the command line (its forms are a stable contract: docs/command-line.md).
#include "hv/core/Error.h"
#include "hv/core/Evaluation.h"
#include "hv/core/FileSystem.h"
#include "hv/core/HandCrop.h"
#include "hv/core/HandLocator.h"
#include "hv/core/InstalledData.h"
#include "hv/core/Json.h"
#include "hv/core/Log.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/Version.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/ViewRenderer.h"
#include "hv/io/AzureKinectRecording.h"
#include "hv/io/CropOutlierFilter.h"
#include "hv/io/DepthImageFile.h"
#include "hv/io/HandViewRecording.h"
#include "hv/io/PointCloudFile.h"
#include "hv/io/RealSenseBagRecording.h"
#include "hv/io/RecordingSource.h"
#include "hv/io/SuccessCurvePlot.h"
#include "hv/io/SyntheticRecordingSource.h"
#include "hv/io/UvdResultFile.h"
#include "hv/io/ViewImageWriter.h"

#include "AnalyzeCommand.h"
#include "AnnotationsCommand.h"
#include "BenchCommand.h"
#include "ClutterOption.h"
#include "CompareCommand.h"
#include "ConvertCommand.h"
#include "TrainCommand.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>

namespace {

// `handview info PATH`: what a model bundle or a depth image holds, loaded fully and strictly.
int info(const std::string& path, bool json) {
  hv::Json out;
  if (hv::FileSystem::isFile(hv::FileSystem::join(path, "model.json"))) {
    const auto bundle = hv::ModelBundle::load(path);
    const hv::ModelBundleInfo& i = bundle->info();
    const auto counts = bundle->parameterCounts();
    out["kind"] = "model bundle";
    out["name"] = i.name;
    out["joint_layout"] = i.jointLayout;
    out["joints"] = bundle->jointCount();
    out["camera"] = hv::datasetName(i.camera);
    out["cube_mm"] = hv::Json::array({i.cubeMm.x(), i.cubeMm.y(), i.cubeMm.z()});
    out["backbone"] = i.backbone;
    out["views"] = i.views;
    out["student"] = i.hasStudent;
    out["random_weights"] = i.randomWeights;
    out["parameters"]["a2j"] = counts.a2j;
    out["parameters"]["teacher"] = counts.teacher;
    out["parameters"]["student"] = counts.student;
    if (!i.source.is_null()) out["source"] = i.source;
    if (!i.metrics.is_null()) out["metrics"] = i.metrics;
    if (!json) {
      std::cout << "model bundle " << i.name << (i.randomWeights ? " (RANDOM, UNTRAINED WEIGHTS)" : "") << "\n"
                << "  joints      " << i.jointLayout << " (" << bundle->jointCount() << ")\n"
                << "  camera      " << hv::datasetName(i.camera) << ", cube " << i.cubeMm.x() << " mm\n"
                << "  A2J         " << i.backbone << ", " << counts.a2j << " parameters\n"
                << "  teacher     " << counts.teacher << " parameters\n"
                << "  student     " << (i.hasStudent ? std::to_string(counts.student) + " parameters" : "none") << "\n";
      if (!i.source.is_null()) std::cout << "  source      " << i.source.dump() << "\n";
      if (!i.metrics.is_null()) std::cout << "  metrics     " << i.metrics.dump() << "\n";
      return 0;
    }
  } else if (hv::FileSystem::isDirectory(path) || hv::SyntheticRecordingSource::isUri(path) ||
             hv::RealSenseBagRecording::looksLikeRealSenseBag(path) ||
             hv::AzureKinectRecording::looksLikeAzureKinect(path)) {
    const auto recording = hv::openRecording(path);
    const hv::CameraIntrinsics K = recording->intrinsics();
    // A sensor's recording: which of its streams is read, and the span of its frames' own timestamps.
    std::string stream;
    std::int64_t firstUs = 0, lastUs = 0;
    const int last = recording->frameCount() - 1;
    if (const auto* bag = dynamic_cast<const hv::RealSenseBagRecording*>(recording.get())) {
      stream = bag->streamDescription();
      firstUs = bag->timestampUs(0), lastUs = bag->timestampUs(last);
    } else if (const auto* kinect = dynamic_cast<const hv::AzureKinectRecording*>(recording.get())) {
      stream = kinect->streamDescription();
      firstUs = kinect->timestampUs(0), lastUs = kinect->timestampUs(last);
    }
    if (!stream.empty()) {
      out["stream"] = stream;
      out["timestamps_us"] = hv::Json::array({firstUs, lastUs});
    }
    out["kind"] = "recording";
    out["name"] = recording->name();
    out["frames"] = recording->frameCount();
    out["width"] = K.width;
    out["height"] = K.height;
    out["camera"] = hv::Json::array({K.fx, K.fy, K.u0, K.v0});
    out["joint_layout"] = recording->jointLayout();
    for (int i = 0; i < recording->frameCount(); ++i) recording->frame(i).validate();  // strict: every frame
    if (!json) {
      std::cout << "recording " << recording->name() << ": " << recording->frameCount() << " frames, " << K.width << "x"
                << K.height << ", fx " << K.fx << ", ground truth "
                << (recording->jointLayout().empty() ? std::string("none") : recording->jointLayout()) << "\n";
      if (!stream.empty()) {
        std::cout << "  stream      " << stream << "\n"
                  << "  camera      fx " << K.fx << ", fy " << K.fy << ", centre " << K.u0 << ", " << K.v0 << "\n"
                  << "  timestamps  " << firstUs << " to " << lastUs << " us (" << (lastUs - firstUs) / 1e6 << " s)\n";
      }
      return 0;
    }
  } else if (hv::FileSystem::isFile(path) && hv::FileSystem::extension(path) == ".png") {
    const hv::DepthFrame frame = hv::DepthImageFile::read(path);
    int measured = 0;
    float nearest = 0, farthest = 0;
    for (float d : frame.depthMm) {
      if (d <= 0) continue;
      nearest = measured ? std::min(nearest, d) : d;
      farthest = measured ? std::max(farthest, d) : d;
      ++measured;
    }
    out["kind"] = "depth image";
    out["width"] = frame.width();
    out["height"] = frame.height();
    out["measured_pixels"] = measured;
    out["depth_range_mm"] = hv::Json::array({double(nearest), double(farthest)});
    if (!json) {
      std::cout << "depth image " << frame.name << ": " << frame.width() << "x" << frame.height() << ", " << measured
                << " measured pixels, " << nearest << "-" << farthest << " mm\n";
      return 0;
    }
  } else {
    throw hv::Error(path + ": neither a model bundle, a recording nor a depth image (.png)");
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

// `handview eval`: each prediction file against the ground truth, as the community toolkit computes it.
int eval(const std::string& datasetName, const std::string& gtPath, const std::vector<std::string>& predPaths,
         bool json, const std::string& csvPath, const std::string& plotPath) {
  const hv::Dataset dataset = hv::datasetFromName(datasetName);
  hv::CameraIntrinsics K = hv::Evaluation::toolkitIntrinsics(dataset);
  std::vector<Eigen::MatrixX3d> gt;
  if (hv::FileSystem::isDirectory(gtPath) || gtPath.rfind("synth:", 0) == 0) {
    // A recording's own ground truth (xyz, mm) and camera: predictions in its UVD are read with that camera.
    const auto recording = hv::openRecording(gtPath);
    K = recording->intrinsics();
    for (int i = 0; i < recording->frameCount(); ++i) {
      const hv::DepthFrame frame = recording->frame(i);
      if (!frame.groundTruthXyzMm) throw hv::Error(gtPath + ": frame " + std::to_string(i) + " has no ground truth");
      gt.push_back(*frame.groundTruthXyzMm);
    }
    if (gt.empty()) throw hv::Error(gtPath + ": the recording has no frames");
  } else {
    gt = hv::Evaluation::toXyz(hv::UvdResultFile::read(gtPath), K);
  }
  std::vector<hv::MethodEvaluation> methods;
  for (const std::string& path : predPaths) {
    const auto pred = hv::Evaluation::toXyz(hv::UvdResultFile::read(path, static_cast<int>(gt[0].rows())), K);
    methods.push_back(hv::Evaluation::evaluate(hv::FileSystem::stem(path), gt, pred));
  }
  const int thresholds[] = {10, 20, 30, 40};
  if (json) {
    hv::Json out;
    hv::Json list = hv::Json::array();
    for (const auto& m : methods) {
      hv::Json entry;
      entry["name"] = m.name;
      entry["frames"] = m.frames;
      entry["mean_error_mm"] = m.meanErrorMm;
      hv::Json perJoint = hv::Json::array();
      for (double e : m.perJointErrorMm) perJoint.emplace_back(e);
      entry["per_joint_error_mm"] = std::move(perJoint);
      for (int t : thresholds) entry["success_rate"][std::to_string(t)] = m.successRate(t);
      list.push_back(std::move(entry));
    }
    out["dataset"] = datasetName;
    out["intrinsics"] = hv::Json::array({K.fx, K.fy, K.u0, K.v0});
    out["methods"] = std::move(list);
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%s, %d frames, intrinsics fx %.2f fy %.2f u0 %.1f v0 %.1f\n", datasetName.c_str(), methods[0].frames,
                K.fx, K.fy, K.u0, K.v0);
    std::printf("%-32s %10s %8s %8s %8s %8s\n", "method", "mean (mm)", "S@10", "S@20", "S@30", "S@40");
    for (const auto& m : methods) {
      std::printf("%-32s %10.3f %7.2f%% %7.2f%% %7.2f%% %7.2f%%\n", m.name.c_str(), m.meanErrorMm,
                  100 * m.successRate(10), 100 * m.successRate(20), 100 * m.successRate(30), 100 * m.successRate(40));
    }
  }
  if (!csvPath.empty()) {
    std::ofstream csv(csvPath);
    csv << "method,frames,mean_error_mm";
    for (size_t j = 0; j < methods[0].perJointErrorMm.size(); ++j) csv << ",joint" << j << "_mm";
    for (int t = 0; t <= 84; ++t) csv << ",success_" << t << "mm";
    csv << "\n";
    for (const auto& m : methods) {
      csv << m.name << "," << m.frames << "," << m.meanErrorMm;
      for (double e : m.perJointErrorMm) csv << "," << e;
      for (double s : m.successCurve) csv << "," << s;
      csv << "\n";
    }
    if (!csv.flush()) throw hv::Error(csvPath + ": cannot write");
  }
  if (!plotPath.empty()) hv::SuccessCurvePlot::write(plotPath, methods);
  return 0;
}

// `handview render`: the 25 virtual views of a depth image, as the method renders them.
int render(const std::string& path, int frameIndex, const std::string& outDir, const std::string& cameraName,
           double cubeMm, bool json, const std::string& prefilter, const std::string& cloudPath) {
  std::optional<hv::CameraIntrinsics> camera;
  if (!cameraName.empty()) camera = hv::CameraIntrinsics::preset(hv::datasetFromName(cameraName));
  const hv::DepthFrame frame = hv::openRecording(path, camera)->frame(frameIndex);
  hv::HandLocator::Options options;
  options.cubeMm = cubeMm;
  const Eigen::Vector3d centre = hv::HandLocator(options).find(frame);
  hv::HandCrop crop = hv::HandCrop::fromFrame(frame, centre, Eigen::Vector3d::Constant(cubeMm));
  hv::CropOutlierFilterOptions filter;
  filter.method = hv::CropOutlierFilterOptions::methodFromName(prefilter);
  const int removed = hv::CropOutlierFilter::apply(crop, frame.intrinsics, filter);
  const hv::VirtualCameraRig rig = hv::VirtualCameraRig::grid25();
  const hv::ViewGeometry geometry(crop, frame.intrinsics, rig);
  std::vector<hv::ViewRenderParams> params;
  for (int n = 0; n < rig.size(); ++n) params.push_back(geometry.renderParams(n));
  constexpr int kSize = hv::ViewRenderer::kSize;
  std::vector<std::int32_t> views(static_cast<size_t>(rig.size()) * kSize * kSize);
  hv::ViewRenderer::renderCpu(crop.depthMm.data(), 1, params.data(), rig.size(), views.data());

  hv::FileSystem::makeDirectories(outDir);
  if (!cloudPath.empty()) hv::PointCloudFile::write(cloudPath, hv::PointCloudFile::fromCrop(crop, frame.intrinsics));
  const float nearMm = static_cast<float>(centre.z() - cubeMm / 2), farMm = static_cast<float>(centre.z() + cubeMm / 2);
  for (int n = 0; n < rig.size(); ++n) {
    const std::int32_t* view = views.data() + static_cast<size_t>(n) * kSize * kSize;
    char name[32];
    std::snprintf(name, sizeof name, "view%02d", n);
    hv::ViewImageWriter::writeDepth16(hv::FileSystem::join(outDir, std::string(name) + "_depth.png"), view, kSize,
                                      kSize);
    hv::ViewImageWriter::writeColour(hv::FileSystem::join(outDir, std::string(name) + "_colour.png"), view, kSize,
                                     kSize, nearMm, farMm);
  }
  hv::ViewImageWriter::writeContactSheet(hv::FileSystem::join(outDir, "views.png"), views, rig.size(), kSize, 5, nearMm,
                                         farMm);
  if (json) {
    hv::Json out;
    out["image"] = path;
    out["hand_centre_uvd"] = hv::Json::array({centre.x(), centre.y(), centre.z()});
    out["views"] = rig.size();
    out["prefilter_removed_pixels"] = removed;
    if (!cloudPath.empty()) out["cloud"] = cloudPath;
    out["out"] = outDir;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "hand at u " << centre.x() << ", v " << centre.y() << ", " << centre.z() << " mm; wrote " << rig.size()
              << " views (view00..view24 _depth.png, _colour.png) and views.png to " << outDir << "\n";
  }
  return 0;
}

// `handview synth`: a recording of the procedural hand with exact ground truth.
int synth(const std::string& outDir, int frames, std::uint64_t seed, bool sequence, const std::string& cameraName,
          const std::string& clutter, bool force, bool quiet) {
  hv::SyntheticRecordingOptions options;
  options.frames = frames;
  options.seed = seed;
  options.sequence = sequence;
  options.clutter = hv::SceneClutter::fromNames(clutter);
  options.camera = hv::datasetFromName(cameraName);
  const hv::SyntheticRecording recording(options);
  hv::HandViewRecording::write(
      outDir, recording.name(), frames,
      [&](int i) {
        if (!quiet && (i % 25 == 0 || i + 1 == frames))
          std::cerr << "synth: frame " << i + 1 << " of " << frames << "\n";
        return recording.frame(i);
      },
      force);
  if (!quiet) std::cerr << "synth: wrote " << frames << " frames to " << outDir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The libraries report through hv::Log and never print; the command line says what they say on stderr.
  hv::Log::setSink(
      [](hv::LogLevel, const std::string& message) { std::fprintf(stderr, "handview: %s\n", message.c_str()); });
  CLI::App app{
      "handview: 3D hand pose from depth images with virtual view selection.\n"
      "Examples:\n"
      "  handview --version\n"
      "  handview info models/official-nyu      # what a model bundle holds\n"
      "  handview info frame.png --json",
      "handview"};
  bool version = false;
  app.add_flag("--version", version, "Print the versions of HandView and its libraries");
  app.require_subcommand(0, 1);

  CLI::App* infoCommand =
      app.add_subcommand("info", "What a model bundle, recording or depth image holds (loads it strictly)");
  infoCommand->footer("Example:\n  handview info models/official-nyu --json");
  std::string infoPath;
  bool infoJson = false;
  infoCommand->add_option("PATH", infoPath, "A model bundle folder, a recording or a depth image")->required();
  infoCommand->add_flag("--json", infoJson, "Print one JSON document");

  CLI::App* evalCommand = app.add_subcommand("eval", "Evaluate result files against ground truth (community protocol)");
  evalCommand->footer(
      "Example:\n  handview eval --dataset nyu --gt nyu_test_groundtruth_label.txt \\\n"
      "      --pred CVPR18_NYU_V2V_PoseNet.txt ours.txt --csv table.csv --plot curves.png");
  std::string evalDataset, evalGt, evalCsv, evalPlot;
  std::vector<std::string> evalPred;
  bool evalJson = false;
  evalCommand->add_option("--dataset", evalDataset, "nyu, icvl, hands2019, msra or generic (sets the toolkit camera)")
      ->required()
      ->check(CLI::IsMember(hv::datasetNames()));
  evalCommand
      ->add_option("--gt", evalGt,
                   "Ground truth: UVD text (one frame per line), or a recording with ground truth "
                   "(its own camera then reads the predictions)")
      ->required();
  evalCommand->add_option("--pred", evalPred, "One or more predictions, UVD text")->required();
  evalCommand->add_flag("--json", evalJson, "Print one JSON document");
  evalCommand->add_option("--csv", evalCsv, "Also write per-joint errors and the success curve as CSV");
  evalCommand->add_option("--plot", evalPlot, "Also write the success curves as a PNG plot");

  CLI::App* renderCommand = app.add_subcommand("render", "Write the 25 virtual views of a frame as PNG images");
  renderCommand->footer(
      "Example:\n  handview render frame.png --out views/   # views/view00_depth.png ... views/views.png");
  std::string renderPath, renderOut, renderCamera;
  int renderFrame = 0;
  double renderCube = 250;
  bool renderJson = false;
  renderCommand->add_option("RECORDING", renderPath, "A recording folder, a folder of depth PNGs or one PNG")
      ->required();
  std::string renderPrefilter = "none", renderCloud;
  renderCommand
      ->add_option("--prefilter", renderPrefilter, "Flying-pixel removal before rendering: none, statistical, radius")
      ->check(CLI::IsMember({"none", "statistical", "radius"}));
  renderCommand->add_option("--cloud", renderCloud,
                            "Also write the crop's point cloud (.pcd or .ply, original camera, mm)");
  renderCommand->add_option("--frame", renderFrame, "Frame index, from 0");
  renderCommand->add_option("--out", renderOut, "Folder for the images")->required();
  renderCommand->add_option("--camera", renderCamera, "Camera preset (default: from the image size)")
      ->check(CLI::IsMember(hv::datasetNames()));
  renderCommand->add_option("--cube", renderCube, "Crop cube edge in mm")->check(CLI::Range(50.0, 1000.0));
  renderCommand->add_flag("--json", renderJson, "Print one JSON document");

  CLI::App* synthCommand = app.add_subcommand("synth", "Write a recording of the procedural hand with ground truth");
  synthCommand->footer(
      "Examples:\n  handview synth --out demo --frames 150 --seed 1 --sequence\n"
      "  handview synth --out hard --frames 200 --seed 2 --sequence --clutter all   # or "
      "synth:2:200:sequence:clutter=all");
  std::string synthOut, synthCamera = "nyu", synthClutter = "none";
  int synthFrames = 100;
  std::uint64_t synthSeed = 0;
  bool synthSequence = false, synthForce = false, synthQuiet = false;
  synthCommand->add_option("--out", synthOut, "Recording folder to write")->required();
  synthCommand->add_option("--frames", synthFrames, "Number of frames")->check(CLI::Range(1, 10000000));
  synthCommand->add_option("--seed", synthSeed, "Random seed: the same seed gives the same recording");
  synthCommand->add_flag("--sequence", synthSequence, "Smooth motion (for demos) instead of independent poses");
  synthCommand->add_option("--camera", synthCamera, "Camera preset")->check(CLI::IsMember(hv::datasetNames()));
  hv::cli::addClutterOption(synthCommand, synthClutter, "none");
  synthCommand->add_flag("--force", synthForce, "Write over a recording already in --out");
  synthCommand->add_flag("--quiet", synthQuiet, "No progress on stderr");

  AnalyzeCommand analyze(app);
  MergeCommand merge(app);
  CompareCommand compare(app);
  BenchCommand bench(app);
  TrainCommand train(app);
  AnnotationsCommand annotations(app);
  ConvertCommand convert(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2 (docs/command-line.md)
  }
  try {
    if (version) {
      std::cout << "handview " << hv::handViewVersion() << " (LibTorch " << hv::torchVersion() << ", CUDA kernels "
                << (hv::builtWithCuda() ? "built" : "not built") << ")\n"
                << "  bundled model  " << hv::InstalledData::bundledModelDirectory() << "\n"
                << "  demo recording " << hv::InstalledData::demoRecordingDirectory() << "\n";
      return 0;
    }
    if (*infoCommand) return info(infoPath, infoJson);
    if (*evalCommand) return eval(evalDataset, evalGt, evalPred, evalJson, evalCsv, evalPlot);
    if (*synthCommand)
      return synth(synthOut, synthFrames, synthSeed, synthSequence, synthCamera, synthClutter, synthForce, synthQuiet);
    if (analyze.chosen()) return analyze.run();
    if (merge.chosen()) return merge.run();
    if (compare.chosen()) return compare.run();
    if (bench.chosen()) return bench.run();
    if (train.chosen()) return train.run();
    if (annotations.chosen()) return annotations.run();
    if (convert.chosen()) return convert.run();
    if (*renderCommand) {
      return render(renderPath, renderFrame, renderOut, renderCamera, renderCube, renderJson, renderPrefilter,
                    renderCloud);
    }
  } catch (const CLI::ParseError& e) {  // a combination of options only the command itself can judge
    std::cerr << "handview: " << e.what() << "\n";
    return 2;
  } catch (const hv::Error& e) {
    std::cerr << "handview: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    // LibTorch's errors carry a C++ backtrace after their message: of no use to the reader.
    const std::string what = e.what();
    std::cerr << "handview: " << what.substr(0, what.find("\nException raised from")) << "\n";
    return 1;
  }
  std::cout << app.help();
  return 0;
}
