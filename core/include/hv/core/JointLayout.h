// Joint layouts of the supported datasets: names, bones, finger colours and the hand-centre rule.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace hv {

enum class Finger { Thumb, Index, Middle, Ring, Little, Palm };

struct JointLayout {
  std::string name;  // "nyu14", "icvl16", "hands2019", "handview21"
  std::vector<std::string> jointNames;
  std::vector<Finger> jointFingers;        // which finger (or the palm) each joint belongs to
  std::vector<std::pair<int, int>> bones;  // parent -> child joint indices
  std::vector<int> centreJoints;           // joints averaged for the hand centre (method.md §1.1)

  int jointCount() const { return static_cast<int>(jointNames.size()); }
  // Mean of the centre joints (rows of joints, mm): the official hand-centre rule of the dataset.
  Eigen::Vector3d centreFromJoints(const Eigen::MatrixX3d& jointsMm) const;

  static const JointLayout& nyu14();
  static const JointLayout& icvl16();
  static const JointLayout& hands2019();   // the 21 joints in the order the Hands2019/BigHand files store them
  static const JointLayout& handView21();  // our synthetic data: wrist, then thumb..little from base to tip
  static const JointLayout& byName(const std::string& name);

  // Which of the 36 joints in NYU's joint_data.mat the 14 evaluated ones are, in nyu14() order.
  static const std::vector<int>& nyu36ToNyu14();
  // Maps a Hands2019 file row (21 joints) to HandView-21 order: handView[i] = file[hands2019ToHandView21()[i]].
  static const std::array<int, 21>& hands2019ToHandView21();
};

// Display colour of each finger (RGB 0..255), shared by every skeleton drawing.
std::array<unsigned char, 3> fingerColour(Finger finger);

}  // namespace hv
