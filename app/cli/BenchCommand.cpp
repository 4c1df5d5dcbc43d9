#include "BenchCommand.h"

#include "AnalyzeCommand.h"
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/core/SyntheticRecording.h"
#include "hv/core/TrainingSet.h"
#include "hv/core/Version.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <deque>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>

namespace {

struct Column {
  const char* name;
  hv::Selector selector;
  int views;
  hv::Fusion fusion;
};

// The official table's columns; "single view" is A2J on the original view alone.
const Column kColumns[] = {
    {"UNIFORM-25", hv::Selector::Uniform, 25, hv::Fusion::Confidence},
    {"SELECT-3", hv::Selector::Teacher, 3, hv::Fusion::Confidence},
    {"LIGHT-1", hv::Selector::Student, 1, hv::Fusion::Confidence},
    {"LIGHT-3", hv::Selector::Student, 3, hv::Fusion::Confidence},
    {"LIGHT-15", hv::Selector::Student, 15, hv::Fusion::Confidence},
    {"single view", hv::Selector::Uniform, 1, hv::Fusion::Mean},
};

// A column's --columns name: what the table prints, with a hyphen for the space ("single-view").
std::string optionName(const Column& c) {
  std::string name = c.name;
  std::replace(name.begin(), name.end(), ' ', '-');
  return name;
}

// The column a --columns name stands for, in any case ("uniform-25", "Single-View"), or null.
const Column* findColumn(const std::string& name) {
  const auto lower = [](std::string n) {
    for (char& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return n;
  };
  for (const Column& c : kColumns) {
    if (lower(optionName(c)) == lower(name)) return &c;
  }
  return nullptr;
}

// "UNIFORM-25, SELECT-3, …" + beforeLast + "single-view", for the help and the usage error.
std::string optionNames(const std::string& beforeLast) {
  std::string names;
  const std::size_t count = std::size(kColumns);
  for (std::size_t i = 0; i < count; ++i) {
    names += (i == 0 ? "" : i + 1 == count ? beforeLast : ", ") + optionName(kColumns[i]);
  }
  return names;
}

}  // namespace

BenchCommand::BenchCommand(CLI::App& app) {
  command_ = app.add_subcommand("bench", "Frames per second of the pipeline (the official table's columns)");
  command_->footer(
      "Examples:\n"
      "  handview bench --device cuda --precision bf16      # random ResNet-50 weights, as the official figures\n"
      "  handview bench --device cpu --model models/handview-synth-r18 --batch 8 --json\n"
      "Frames are synthetic hand crops in host memory; a frame's time runs from its crop to its fused joints.");
  command_->add_option("--device", device_, "cpu or cuda (default: the fastest available)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  command_->add_option("--model", model_,
                       "A model bundle (default: random weights with --backbone, as the official figures)");
  command_->add_option("--backbone", backbone_, "Backbone of the random-weight model")
      ->check(CLI::IsMember({"resnet18", "resnet34", "resnet50"}));
  command_->add_option("--batch", batch_, "Largest batch tried: 1, 8, then doubling up to it")
      ->check(CLI::PositiveNumber);
  command_->add_option("--frames", frames_, "Distinct frames cycled through")->check(CLI::PositiveNumber);
  command_->add_option("--seconds", seconds_, "Time per measurement (at least one batch)")->check(CLI::PositiveNumber);
  command_->add_option("--columns", columns_, "Only these columns, comma-separated: " + optionNames(", "))
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& name) {
            return findColumn(name) ? std::string() : "no column " + name + " (" + optionNames(" or ") + ")";
          },
          "COLUMN"));
  gpu_.addTo(*command_);
  command_->add_flag("--json", json_, "Print one JSON document");
}

int BenchCommand::run() const {
  const hv::Device device = device_.empty() ? hv::fastestDevice() : hv::deviceFromName(device_);
  std::shared_ptr<hv::ModelBundle> bundle;
  if (!model_.empty()) {
    bundle = hv::ModelBundle::load(model_);
  } else {
    hv::ModelBundleInfo info;  // the official NYU model's shape: 14 joints
    info.backbone = backbone_;
    bundle = hv::ModelBundle::createRandom(info, 0);
  }
  if (!bundle->info().hasStudent)
    throw hv::Error(model_ + ": the benchmark needs a bundle with a student (LIGHT columns)");
  const hv::Pipeline pipeline(bundle, gpu_.pipelineOptions(device, true));  // a benchmark measures the steady state

  hv::SyntheticRecordingOptions o;
  o.frames = frames_;
  o.seed = 1000003;
  const hv::TrainingSet set =
      hv::TrainingSet::fromSynthetic(hv::SyntheticRecording(o), bundle->info().cubeMm, 0, frames_);
  if (set.empty()) throw hv::Error("no synthetic frame had a hand in the cube");

  std::vector<Column> columns;
  for (const Column& c : kColumns) {
    const bool asked =
        std::any_of(columns_.begin(), columns_.end(), [&](const std::string& name) { return findColumn(name) == &c; });
    if (columns_.empty() || asked) columns.push_back(c);
  }

  std::vector<int> batches = {1};
  for (int b = 8; b <= batch_; b *= 2) batches.push_back(b);
  if (device == hv::Device::Cpu) batches.resize(std::min<size_t>(batches.size(), 2));  // the CPU runs frame by frame

  hv::Json rows = hv::Json::array();
  std::cerr << "bench: " << bundle->info().backbone << " ("
            << (bundle->info().randomWeights ? "random weights" : bundle->info().name) << "), "
            << hv::deviceName(device) << ", " << gpu_.summary(pipeline) << ", " << set.size() << " frames\n";
  if (!json_) {
    std::cout << std::left << std::setw(7) << "batch";
    for (const Column& c : columns) std::cout << std::right << std::setw(13) << c.name;
    std::cout << "   (frames/s)\n";
  }
  size_t next = 0;
  std::string outOfMemory;  // why a batch did not fit: larger ones are not tried
  for (int b : batches) {
    if (!outOfMemory.empty()) break;
    hv::Json row;
    row["batch"] = b;
    if (!json_) std::cout << std::left << std::setw(7) << b << std::flush;
    for (const Column& c : columns) {
      hv::SelectionOptions options;
      options.selector = c.selector;
      options.views = c.views;
      options.fusion = c.fusion;
      auto batchOf = [&] {
        std::vector<hv::HandCrop> crops;
        std::vector<hv::CameraIntrinsics> cameras;
        for (int k = 0; k < b; ++k, ++next) {
          crops.push_back(set[next % set.size()].crop);
          cameras.push_back(set[next % set.size()].intrinsics);
        }
        return std::pair{crops, cameras};
      };
      // Up to `depth` batches queued on the GPU: the next is started before the oldest is waited for.
      const size_t depth = static_cast<size_t>(pipeline.batchesInFlight());
      std::deque<hv::BatchInFlight> queue;
      const auto startOne = [&] {
        const auto [crops, cameras] = batchOf();
        queue.push_back(pipeline.startBatch(crops, cameras, options));
      };
      const auto finishOldest = [&] {
        pipeline.finishBatch(queue.front());  // host results: the GPU has finished that batch
        queue.pop_front();
      };
      long done = 0;
      double elapsed = 0;
      try {
        for (size_t warm = 0; warm < (device == hv::Device::Cuda ? 3 * depth : 1); ++warm) {
          startOne();
          if (queue.size() == depth) finishOldest();
        }
        while (!queue.empty()) finishOldest();
        const auto start = std::chrono::steady_clock::now();
        while (elapsed < seconds_ || done == 0) {
          startOne();
          if (queue.size() == depth) {
            finishOldest();
            done += b;
          }
          elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        for (; !queue.empty(); done += b) finishOldest();
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } catch (const hv::GpuMemoryError& e) {
        if (outOfMemory.empty()) outOfMemory = e.what();
        row[c.name] = nullptr;  // null: did not fit
        if (!json_) std::cout << std::right << std::setw(13) << "no memory" << std::flush;
        continue;
      }
      const double fps = done / elapsed;
      row[c.name] = fps;
      if (!json_)
        std::cout << std::right << std::setw(13) << std::fixed << std::setprecision(fps < 100 ? 1 : 0) << fps
                  << std::flush;
    }
    if (!json_) std::cout << "\n";
    rows.push_back(row);
  }
  if (!outOfMemory.empty()) std::cerr << "bench: " << outOfMemory << "; larger batches were not tried\n";
  if (json_) {
    hv::Json out;
    out["device"] = hv::deviceName(device);
    out["backbone"] = bundle->info().backbone;
    out["random_weights"] = bundle->info().randomWeights;
    gpu_.describe(out, pipeline);
    out["threads"] = static_cast<int>(std::thread::hardware_concurrency());
    out["libtorch"] = hv::torchVersion();
    out["rows"] = rows;
    std::cout << out.dump(2) << "\n";
  }
  return 0;
}
