// A procedural articulated hand (HandView-21 joints) with a smooth capsule surface, rendered as a depth
// camera would see it. Sizes and joint limits: docs/synthetic-hand.md.
#pragma once

#include "hv/core/DepthFrame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace hv {

struct HandPose {
  // Per finger (index, middle, ring, little): MCP flexion and abduction, PIP and DIP flexion (degrees).
  std::array<double, 4> mcpFlex{}, mcpAbduct{}, pipFlex{}, dipFlex{};
  // Thumb: CMC flexion and abduction, MCP and IP flexion (degrees).
  double thumbCmcFlex = 0, thumbCmcAbduct = 30, thumbMcpFlex = 0, thumbIpFlex = 0;
  double wristFlex = 0, wristDeviation = 0;                      // degrees
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // hand frame -> camera frame
  Eigen::Vector3d centreMm{0, 0, 450};                           // where the palm's centre goes (camera frame)
  // The forearm, from the wrist (camera frame, unit length); zero: straight on from the unbent hand.
  Eigen::Vector3d forearmDirection = Eigen::Vector3d::Zero();
  double forearmLengthMm = 260;  // for a 190 mm hand; scaled with the hand
};

struct HandShape {
  double handLengthMm = 190;                         // wrist crease to middle fingertip
  std::array<double, 5> fingerScale{1, 1, 1, 1, 1};  // thumb..little, a few per cent around 1
};

struct SensorModel {
  double noiseAt500Mm = 1.5;    // depth noise sigma (mm) at 0.5 m, growing with the square of depth
  double grazingLimitDeg = 72;  // surfaces seen at a steeper angle return no depth
  bool enabled = true;
};

class SyntheticHand {
 public:
  SyntheticHand(HandShape shape = HandShape()) : shape_(shape) {}

  // The 21 joints in HandView-21 order, camera frame (mm).
  Eigen::MatrixX3d joints(const HandPose& pose) const;
  // Segment length (mm) of bone `bone` of JointLayout::handView21().bones, for this hand.
  double boneLengthMm(int bone) const;

  // Depth image (mm) of the hand, its forearm and optional clutter; ground truth joints attached. Its rows
  // are traced on every core, unless the calling thread holds a SerialScope (callers that already keep
  // every core busy with one frame each).
  class SerialScope {
   public:
    SerialScope();
    ~SerialScope();
    SerialScope(const SerialScope&) = delete;
    SerialScope& operator=(const SerialScope&) = delete;
  };
  DepthFrame render(const HandPose& pose, const CameraIntrinsics& camera, const SensorModel& sensor,
                    std::uint64_t noiseSeed, double tablePlaneY = 0, double wallZ = 0) const;

  // Joint limits (degrees) the sampler respects.
  struct Limits {
    double mcpFlexMin = -30, mcpFlexMax = 90, pipMax = 110, dipMin = -10, dipMax = 80;
    std::array<double, 4> abductMax{20, 10, 10, 20};
    double thumbCmcFlexMin = -15, thumbCmcFlexMax = 50, thumbCmcAbductMax = 60, thumbMcpMax = 60;
    double thumbIpMin = -15, thumbIpMax = 80;
    double wristFlexMin = -70, wristFlexMax = 80, wristDevMin = -20, wristDevMax = 35;
  };
  static const Limits& limits();

  // Natural articulations: open, fist, point, pinch or random within the limits (DIP ~ 2/3 PIP,
  // neighbouring fingers coupled), under a random global rotation wide enough that viewpoint matters.
  static HandPose samplePose(std::mt19937_64& rng, const Eigen::Vector3d& centreMm);
  static HandShape sampleShape(std::mt19937_64& rng);

 private:
  struct Capsule {
    Eigen::Vector3d a, b;
    double radius;
  };
  std::vector<Capsule> capsules(const HandPose& pose, const Eigen::MatrixX3d& joints) const;
  double scale() const { return shape_.handLengthMm / 190.0; }
  HandShape shape_;
};

}  // namespace hv
