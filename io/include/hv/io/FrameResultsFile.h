// Per-frame results of `handview analyze` and the studio's export: JSON (everything, mergeable), CSV
// (one row per frame) and the community's UVD text. Specified in docs/formats.md.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Json.h"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hv {

struct FrameResult {
  int frame = 0;  // index in the recording
  std::string name;
  std::string error;  // why the frame has no estimate (no hand found, ...); empty when it has one
  Eigen::Vector3d centreUvd = Eigen::Vector3d::Zero();
  std::string centreBy;  // what placed the crop: gt, file, depth (HandLocator) or refined (+ tracked)
  std::optional<Eigen::Vector3d> truthCentreUvd;  // the ground-truth rule's centre, when the frame has ground truth
  std::vector<int> views;                         // selected views, rig order indices
  std::vector<double> weights;                    // their fusion weights
  Eigen::MatrixX3d xyzMm;                         // fused joints, original camera (mm)
  std::optional<double> errorMm;                  // mean joint error against ground truth
  // Filled when the full analysis ran (all 25 views): both nets' logits and each view's joints.
  std::vector<double> teacherLogits, studentLogits;
  // The teacher over each official uniform subset of N < 25 views, by N (UNIFORM-N's confidences; over
  // 25 they are teacherLogits).
  std::map<int, std::vector<double>> uniformTeacherLogits;
  std::vector<Eigen::MatrixX3d> viewXyzMm;
  bool ok() const { return error.empty(); }
};

struct FrameResults {
  std::string recording, model, jointLayout;
  CameraIntrinsics camera;
  Json options;       // selector, views, fusion, locator, device
  std::string shard;  // "i/n" when this holds every n-th frame only
  std::vector<FrameResult> frames;

  // Format from the extension: .json, .csv or .txt (UVD). Written atomically; hv::Error naming the file.
  void write(const std::string& path) const;
  static void writeJson(const std::string& path, const FrameResults& results);
  static void writeCsv(const std::string& path, const FrameResults& results);
  // UVD text of the fused joints, one line per frame; a frame without an estimate cannot be written.
  static void writeUvd(const std::string& path, const FrameResults& results);
  // Strict: unknown fields, wrong types, joint rows of the wrong size are hv::Errors naming the file.
  static FrameResults readJson(const std::string& path);
  // Joins the shards of one --shard split (same recording, model and options; every i of i/n once) into
  // frame order; hv::Error naming the file on overlap, mismatch or a missing shard.
  static FrameResults merge(const std::vector<FrameResults>& shards, const std::vector<std::string>& names);
  double meanErrorMm() const;  // over frames with ground truth and an estimate; NaN when none
};

}  // namespace hv
