// The studio at Hands2019's size (issue 26): synthetic results of N frames (default 125 000, 21 joints,
// every frame's full analysis) for the synthetic recording synth:1:N, written as HDF5 and as JSON (JSON on
// at most 2 500 frames, scaled), then opened in a real StudioDocument; prints the file sizes and speeds,
// the time to open, Next Worst, a frame step (and what of it is the procedural frame's making), the
// resident memory, a new selector's re-selection in the background and the analysis cache written from
// the opened file. Usage: hv_bench_scale [FRAMES] [DIR] [studio]; "studio" opens the files an earlier run
// left in DIR in a fresh process, so that its resident memory is the studio's alone.
#include "hv/core/ModelBundle.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/AnalysisStore.h"
#include "hv/widgets/BackgroundTask.h"
#include "hv/widgets/StudioDocument.h"
#include "hv/widgets/TimelineWidget.h"

#include <malloc.h>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QThread>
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
  QTemporaryDir temporary;
  const QString dir = argc > 2 ? QString(argv[2]) : temporary.path();
  QDir().mkpath(dir);
  // The synthetic recording's analysis cache goes to the data folder: the bench's, not the user's.
  qputenv("XDG_DATA_HOME", QFileInfo(dir + "/data").absoluteFilePath().toUtf8());
  QApplication app(argc, argv);
  const int frames = argc > 1 ? std::atoi(argv[1]) : 125000;
  const bool studioOnly = argc > 3 && std::string(argv[3]) == "studio";
  QDir(dir + "/data").removeRecursively();  // no analysis cache of an earlier run
  const std::string recordingPath = "synth:1:" + std::to_string(frames);
  const auto recording = hv::openRecording(recordingPath);

  hv::ModelBundleInfo info;
  info.name = "scale-bench-tiny";
  info.jointLayout = "handview21";
  info.backbone = "resnet18-tiny";
  const QString model = dir + "/model";
  if (!studioOnly) hv::ModelBundle::createRandom(info, 1)->save(model.toStdString());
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
  double h5Write = 0, h5Mb = 0, jsonWrite = 0, jsonMb = 0, jsonRead = 0, h5Read = 0;
  int jsonFrames = 0;
  bool readBack = true;
  auto start = std::chrono::steady_clock::now();
  if (!studioOnly) {
    std::mt19937 rng(7);
    start = std::chrono::steady_clock::now();
    {
      hv::AnalysisFileWriter writer(h5.toStdString(), header);
      for (int i = 0; i < frames; ++i) writer.append(syntheticFrame(i, joints, rng));
      writer.commit();
    }
    h5Write = seconds(start);
    h5Mb = QFileInfo(h5).size() / 1e6;
    // JSON on a tenth of the frames, at most 2 500: its size and speed grow linearly with them.
    jsonFrames = std::clamp(frames / 10, 1, 2500);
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
    jsonWrite = seconds(start) * frames / jsonFrames;
    jsonMb = QFileInfo(json).size() / 1e6 * frames / jsonFrames;
    results.frames.clear();
    start = std::chrono::steady_clock::now();
    readBack = hv::FrameResults::readJson(json.toStdString()).frames.size() == static_cast<size_t>(jsonFrames);
    jsonRead = seconds(start) * frames / jsonFrames;
    start = std::chrono::steady_clock::now();
    readBack = readBack && hv::resultsOf(hv::AnalysisFileReader(h5.toStdString()), true).frames.size() ==
                               static_cast<size_t>(frames);
    h5Read = seconds(start);
  }
  malloc_trim(0);  // what the files' writing and reading freed goes back: the studio's memory below is its own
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
  start = std::chrono::steady_clock::now();
  const int steps = 20;
  for (int k = 0; k < steps; ++k) document.goToFrame((worst + 977 * k) % frames);
  const double step = seconds(start) / steps;
  start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) (void)recording->frame((worst + 977 * k + 1) % frames);
  const double making = seconds(start) / steps;
  const long openedMb = residentMb("VmRSS:");
  // A new selector: every frame selected anew from the file in the background, the window turning meanwhile.
  hv::SelectionOptions teacher;
  teacher.selector = hv::Selector::Teacher;
  start = std::chrono::steady_clock::now();
  document.setSelectionOptions(teacher);
  const double reselectCall = seconds(start);
  double longestTurn = 0;
  auto turning = [&](auto busy) {
    while (busy()) {
      const auto turn = std::chrono::steady_clock::now();
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      longestTurn = std::max(longestTurn, seconds(turn));
      QThread::msleep(5);
    }
  };
  turning([&] { return document.reselection().has_value() || !document.store().summarised(teacher); });
  const double reselect = seconds(start);
  QCoreApplication::processEvents();  // the task's end, which the timeline hears
  const int teacherWorst = timeline.nextWorst(document.frameIndex());
  const long reselectedMb = residentMb("VmRSS:");
  // The cache, filled from the opened file on a worker once its timer fires.
  start = std::chrono::steady_clock::now();
  QFileInfo cache(document.cachePath());
  turning([&] {
    cache.refresh();
    return !cache.exists() && seconds(start) < 900;
  });
  const double cacheWrite = seconds(start);

  std::printf("frames %d, joints %d, every frame's full analysis\n", frames, joints);
  std::printf("HDF5  %9.0f MB   write %6.1f s   read %6.1f s (all frames to results)\n", h5Mb, h5Write, h5Read);
  std::printf("JSON  %9.0f MB   write %6.1f s   read %6.1f s (scaled from %d frames)\n", jsonMb, jsonWrite, jsonRead,
              jsonFrames);
  std::printf(
      "studio: open results %.2f s; Next Worst %.1f ms (first, the order sorted) then %.1f ms; a frame step %.1f ms "
      "(of it %.1f ms making the procedural frame; frame %d, then %d)\n",
      open, firstWorst * 1e3, nextWorst * 1e3, step * 1e3, making * 1e3, worst, second);
  std::printf("resident: %ld MB before the studio opened them, %ld MB after and stepping (peak %ld MB)\n", beforeMb,
              openedMb, residentMb("VmHWM:"));
  std::printf(
      "new selector: the call %.1f ms, every frame selected anew in the background %.1f s (longest event-loop turn "
      "%.0f ms; worst frame now %d), resident %ld MB\n",
      reselectCall * 1e3, reselect, longestTurn * 1e3, teacherWorst, reselectedMb);
  std::printf("analysis cache from the opened file: written in the background in %.1f s (%s, %.0f MB)\n", cacheWrite,
              qPrintable(document.cachePath()), QFileInfo(document.cachePath()).size() / 1e6);
  return readBack ? 0 : 1;
}
