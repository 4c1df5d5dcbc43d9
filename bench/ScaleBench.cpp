// The studio at Hands2019's size (issue 26): synthetic results of N frames (default 125 000, 21 joints,
// every frame's full analysis) for the synthetic recording synth:1:N, written as HDF5 and as JSON (JSON on
// at most 2 500 frames, scaled), then opened in a real StudioDocument; prints the file sizes and speeds,
// the time to open, Next Worst, a frame step, and the resident memory. Usage: hv_bench_scale [FRAMES] [DIR]
#include "hv/core/ModelBundle.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

namespace {
double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
long residentMb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::string(field).size())) / 1024;
  }
  return -1;
}
// A plausible frame: 25 views scattered around a pose, logits favouring some views.
hv::AnalysedFrame syntheticFrame(int index, int joints, std::mt19937& rng) {
  std::normal_distribution<double> noise(0, 6);
  hv::FrameAnalysis a;
  a.crop.centreUvd = {320, 240, 500};
  a.crop.centreXyzMm = {0, 0, 500};
  a.crop.cubeMm = {250, 250, 250};
  a.crop.cropTrans.setIdentity();
  Eigen::MatrixX3d truth(joints, 3);
  for (int j = 0; j < joints; ++j) truth.row(j) << 5.0 * j + noise(rng), 3.0 * j + noise(rng), 500 + noise(rng);
  for (int v = 0; v < 25; ++v) {
    hv::ViewJoints vj;
    vj.xyzMm = truth;
    for (int j = 0; j < joints; ++j)
      for (int k = 0; k < 3; ++k) vj.xyzMm(j, k) += noise(rng) * (1 + v % 5);
    a.views.push_back(vj);
    a.teacherLogits.push_back(noise(rng) / 3);
    a.studentLogits.push_back(noise(rng) / 3);
  }
  for (int n : {1, 3, 9, 15}) {
    a.uniformTeacherLogits[n].clear();
    for (int k = 0; k < n; ++k) a.uniformTeacherLogits[n].push_back(noise(rng) / 3);
  }
  a.uniformTeacherLogits[25] = a.teacherLogits;
  return hv::AnalysedFrame::keep(index, "frame " + std::to_string(index), a, truth);
}
}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  const int frames = argc > 1 ? std::atoi(argv[1]) : 125000;
  QTemporaryDir temporary;
  const QString dir = argc > 2 ? QString(argv[2]) : temporary.path();
  QDir().mkpath(dir);
  const std::string recordingPath = "synth:1:" + std::to_string(frames);
  const auto recording = hv::openRecording(recordingPath);

  hv::ModelBundleInfo info;
  info.name = "scale-bench-tiny";
  info.jointLayout = "handview21";
  info.backbone = "resnet18-tiny";
  const QString model = dir + "/model";
  hv::ModelBundle::createRandom(info, 1)->save(model.toStdString());
  const int joints = hv::ModelBundle::load(model.toStdString())->jointCount();

  hv::AnalysisFileHeader header;
  header.recording = recording->name();
  header.model = info.name;
  header.jointLayout = info.jointLayout;
  header.camera = recording->intrinsics();
  header.options["selector"] = "student";
  header.options["views"] = 3;
  header.options["fusion"] = "confidence";
  header.options["locator"] = "default";
  header.recordingFrames = frames;
  header.joints = joints;
  const QString h5 = dir + "/scale.h5", json = dir + "/scale.json";
  std::mt19937 rng(7);
  auto start = std::chrono::steady_clock::now();
  {
    hv::AnalysisFileWriter writer(h5.toStdString(), header);
    for (int i = 0; i < frames; ++i) writer.append(syntheticFrame(i, joints, rng));
    writer.commit();
  }
  const double h5Write = seconds(start);
  const double h5Mb = QFileInfo(h5).size() / 1e6;
  // JSON on a tenth of the frames, at most 2 500: its size and speed grow linearly with them.
  const int jsonFrames = std::clamp(frames / 10, 1, 2500);
  hv::FrameResults results;
  results.recording = header.recording;
  results.model = header.model;
  results.jointLayout = header.jointLayout;
  results.camera = header.camera;
  results.options = header.options;
  std::mt19937 rng2(7);
  for (int i = 0; i < jsonFrames; ++i)
    results.frames.push_back(syntheticFrame(i, joints, rng2).result(header.selection(), true));
  start = std::chrono::steady_clock::now();
  hv::FrameResults::writeJson(json.toStdString(), results);
  const double jsonWrite = seconds(start) * frames / jsonFrames;
  const double jsonMb = QFileInfo(json).size() / 1e6 * frames / jsonFrames;
  results.frames.clear();
  start = std::chrono::steady_clock::now();
  const hv::FrameResults reread = hv::FrameResults::readJson(json.toStdString());
  const double jsonRead = seconds(start) * frames / jsonFrames;
  start = std::chrono::steady_clock::now();
  const hv::FrameResults h5Results = hv::resultsOf(hv::AnalysisFileReader(h5.toStdString()), true);
  const double h5Read = seconds(start);
  const long beforeMb = residentMb("VmRSS:");

  hv::widgets::StudioDocument document;
  document.loadModel(model);
  document.open(QString::fromStdString(recordingPath));
  hv::widgets::TimelineWidget timeline(&document);
  start = std::chrono::steady_clock::now();
  document.openResults(h5);
  const double open = seconds(start);
  start = std::chrono::steady_clock::now();
  const int worst = timeline.nextWorst(document.frameIndex());
  const double firstWorst = seconds(start);
  start = std::chrono::steady_clock::now();
  const int second = timeline.nextWorst(worst);
  const double nextWorst = seconds(start);
  hv::SelectionOptions teacher;
  teacher.selector = hv::Selector::Teacher;
  start = std::chrono::steady_clock::now();
  document.setSelectionOptions(teacher);
  const double reselect = seconds(start);
  start = std::chrono::steady_clock::now();
  const int steps = 20;
  for (int k = 0; k < steps; ++k) document.goToFrame((worst + 977 * k) % frames);
  const double step = seconds(start) / steps;

  std::printf("frames %d, joints %d, every frame's full analysis\n", frames, joints);
  std::printf("HDF5  %9.0f MB   write %6.1f s   read %6.1f s (all frames to results)\n", h5Mb, h5Write, h5Read);
  std::printf("JSON  %9.0f MB   write %6.1f s   read %6.1f s (scaled from %d frames)\n", jsonMb, jsonWrite, jsonRead,
              jsonFrames);
  std::printf(
      "studio: open results %.2f s; Next Worst %.1f ms (first, errors computed) then %.1f ms; "
      "new selector %.2f s; a frame step %.1f ms (frame %d, then %d)\n",
      open, firstWorst * 1e3, nextWorst * 1e3, reselect, step * 1e3, worst, second);
  std::printf("resident: %ld MB before the studio opened them, %ld MB after (peak %ld MB)\n", beforeMb,
              residentMb("VmRSS:"), residentMb("VmHWM:"));
  return reread.frames.size() == static_cast<size_t>(jsonFrames) &&
                 h5Results.frames.size() == static_cast<size_t>(frames)
             ? 0
             : 1;
}
