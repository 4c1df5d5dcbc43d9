#include "CompareCommand.h"

#include "ProgressLine.h"
#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/JointLayout.h"
#include "hv/core/Json.h"
#include "hv/io/RunComparison.h"

#include <iomanip>
#include <iostream>
#include <sstream>

CompareCommand::CompareCommand(CLI::App& app) {
  command_ =
      app.add_subcommand("compare", "Where two runs over one recording disagree: frames, joints, mean difference");
  command_->footer(
      "Examples:\n"
      "  handview compare ours.h5 official.h5                  # the 10 frames and the joints that differ most\n"
      "  handview compare fp32.json fp16.json --top 50 --json\n"
      "  handview compare before.h5 after.h5 --csv frames.csv  # every common frame's difference");
  command_->add_option("A", a_, "Results of the first run (.json or .h5)")->required();
  command_->add_option("B", b_, "Results of the second run, same recording (.json or .h5)")->required();
  command_->add_option("--top", top_, "How many frames to list (default 10)")->check(CLI::NonNegativeNumber);
  command_->add_flag("--json", json_, "Print one JSON document");
  command_->add_option(
      "--csv", csv_,
      "Also write every common frame: frame,name,difference_mm,worst_joint,worst_joint_mm,error_a_mm,error_b_mm");
}

int CompareCommand::run() const {
  const hv::FrameResults a = hv::readResultsFile(a_), b = hv::readResultsFile(b_);
  const hv::RunComparison c = hv::RunComparison::of(a, b, a_, b_);
  std::vector<std::string> jointNames;
  try {
    jointNames = hv::JointLayout::byName(a.jointLayout).jointNames;
  } catch (const hv::Error&) {
  }
  auto jointName = [&](int j) {
    return j < static_cast<int>(jointNames.size()) ? jointNames[static_cast<size_t>(j)] : "joint " + std::to_string(j);
  };
  const std::vector<size_t> top = c.largest(static_cast<size_t>(top_));
  const std::vector<int> joints = c.jointsByDifference();
  if (!csv_.empty()) {
    std::ostringstream out;
    out << std::setprecision(9) << "frame,name,difference_mm,worst_joint,worst_joint_mm,error_a_mm,error_b_mm\n";
    for (const hv::RunComparison::Frame& f : c.frames) {
      std::string name = f.name;
      if (name.find_first_of(",\"\n") != std::string::npos) {
        std::string quoted = "\"";
        for (char ch : name) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch == '\n' ? ' ' : ch);
        name = quoted + "\"";
      }
      out << f.frame << "," << name << "," << f.differenceMm << "," << jointName(f.worstJoint) << "," << f.worstJointMm
          << ",";
      if (f.errorAMm) out << *f.errorAMm;
      out << ",";
      if (f.errorBMm) out << *f.errorBMm;
      out << "\n";
    }
    hv::AtomicFile::writeText(csv_, out.str());
  }
  if (json_) {
    hv::Json out;
    out["a"]["file"] = hv::Json(a_);
    out["a"]["model"] = hv::Json(a.model);
    out["a"]["options"] = a.options;
    out["b"]["file"] = hv::Json(b_);
    out["b"]["model"] = hv::Json(b.model);
    out["b"]["options"] = b.options;
    out["recording"] = hv::Json(a.recording);
    out["frames"] = hv::Json(static_cast<int>(c.frames.size()));
    out["only_in_a"] = hv::Json(c.onlyA);
    out["only_in_b"] = hv::Json(c.onlyB);
    if (!c.frames.empty()) out["mean_difference_mm"] = hv::Json(c.meanDifferenceMm);
    if (c.meanErrorAMm) out["mean_error_a_mm"] = hv::Json(*c.meanErrorAMm);
    if (c.meanErrorBMm) out["mean_error_b_mm"] = hv::Json(*c.meanErrorBMm);
    hv::Json largest = hv::Json::array();
    for (size_t k : top) {
      const hv::RunComparison::Frame& f = c.frames[k];
      hv::Json j;
      j["frame"] = hv::Json(f.frame);
      j["name"] = hv::Json(f.name);
      j["difference_mm"] = hv::Json(f.differenceMm);
      j["worst_joint"] = hv::Json(jointName(f.worstJoint));
      j["worst_joint_mm"] = hv::Json(f.worstJointMm);
      largest.push_back(j);
    }
    out["largest"] = hv::Json(largest);
    hv::Json perJoint = hv::Json::array();
    for (int j : joints) {
      hv::Json e;
      e["joint"] = hv::Json(jointName(j));
      e["difference_mm"] = hv::Json(c.jointDifferenceMm[static_cast<size_t>(j)]);
      perJoint.push_back(e);
    }
    out["joints"] = hv::Json(perJoint);
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "A: " << a_ << " (" << a.model << ")\nB: " << b_ << " (" << b.model << ")\n"
            << c.frames.size() << " common frames of " << a.recording;
  if (c.onlyA || c.onlyB) std::cout << " (" << c.onlyA << " only in A, " << c.onlyB << " only in B)";
  std::cout << "\n";
  if (c.frames.empty()) return 0;
  std::cout << "mean difference " << ProgressLine::fixed(c.meanDifferenceMm, 2) << " mm";
  if (c.meanErrorAMm)
    std::cout << "; mean error A " << ProgressLine::fixed(*c.meanErrorAMm, 2) << " mm, B "
              << ProgressLine::fixed(*c.meanErrorBMm, 2) << " mm";
  std::cout << "\n\n"
            << std::left << std::setw(8) << "frame" << std::right << std::setw(12) << "diff mm"
            << "  " << std::left << std::setw(18) << "worst joint" << std::right << std::setw(10) << "its mm"
            << "\n";
  for (size_t k : top) {
    const hv::RunComparison::Frame& f = c.frames[k];
    std::cout << std::left << std::setw(8) << f.frame << std::right << std::setw(12)
              << ProgressLine::fixed(f.differenceMm, 2) << "  " << std::left << std::setw(18) << jointName(f.worstJoint)
              << std::right << std::setw(10) << ProgressLine::fixed(f.worstJointMm, 2) << "\n";
  }
  std::cout << "\njoints, largest mean difference first:\n";
  for (size_t k = 0; k < joints.size() && k < 5; ++k)
    std::cout << "  " << std::left << std::setw(18) << jointName(joints[k]) << std::right << std::setw(10)
              << ProgressLine::fixed(c.jointDifferenceMm[static_cast<size_t>(joints[k])], 2) << " mm\n";
  return 0;
}
