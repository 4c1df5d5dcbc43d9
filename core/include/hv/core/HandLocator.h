// Finds the hand centre (com_2d) for the crop: from ground truth, from a seed pixel, or from depth alone.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/JointLayout.h"

#include <Eigen/Core>
#include <optional>

namespace hv {

class HandLocator {
 public:
  struct Options {
    double cubeMm = 250;  // the crop cube: bounds the depth band and the largest hand-sized surface
    double nearMm = 150;  // depth range searched for the hand
    double farMm = 1500;
    double continuityMm = 20;       // neighbour pixels closer than this in depth belong to one surface
    double minHandAreaMm2 = 2500;   // a surface smaller than this (50 x 50 mm) is noise, not a hand
    double surfaceToCentreMm = 10;  // the visible surface lies about this far in front of the joints' mean
    double palmRadiusMm = 60;       // the mean-shift kernel: about the palm's half width plus the knuckles
    int maxIterations = 30;
  };

  HandLocator() = default;
  explicit HandLocator(const Options& options) : options_(options) {}

  // The official rule (method.md §1.1): mean of the layout's centre joints, projected.
  static Eigen::Vector3d fromGroundTruth(const DepthFrame& frame, const JointLayout& layout);

  // What the tools use: the ground-truth rule when the frame has ground truth (as the official code
  // crops), otherwise locate() from depth alone.
  Eigen::Vector3d find(const DepthFrame& frame) const;

  // The surface under pixel (u, v) (or the nearest measured pixel to it), refined inside the cube.
  Eigen::Vector3d fromSeedPixel(const DepthFrame& frame, int u, int v) const;

  // Fully automatic: the nearest sizeable surface, refined inside the cube; with `previousUvd`
  // it first follows the hand from the previous frame: the hand-sized surface nearest to last frame's
  // centre, climbed from there (so it does not jump to a nearer forearm or body), and only when there is
  // none inside last frame's cube the full search. Throws hv::Error when no hand is found.
  Eigen::Vector3d locate(const DepthFrame& frame,
                         const std::optional<Eigen::Vector3d>& previousUvd = std::nullopt) const;

  const Options& options() const { return options_; }

 private:
  // `startXyz`: where the climb to the palm starts (tracking: last frame's centre); null: at the seed.
  Eigen::Vector3d refineFromSeed(const DepthFrame& frame, int seedIndex, std::vector<unsigned char>& visited,
                                 int& surfacePixels, const Eigen::Vector3d* startXyz = nullptr) const;
  Options options_;
};

}  // namespace hv
