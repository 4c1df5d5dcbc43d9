// The joint layouts of NYU, ICVL, Hands2019 and our synthetic HandView-21 hand.
#include "hv/core/JointLayout.h"

#include "hv/core/Error.h"

namespace hv {
namespace {

using F = Finger;

std::vector<int> allJoints(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

JointLayout makeNyu14() {
  JointLayout l;
  l.name = "nyu14";
  l.jointNames = {"little tip", "little mid", "ring tip",  "ring mid",   "middle tip", "middle mid", "index tip",
                  "index mid",  "thumb tip",  "thumb mid", "thumb root", "wrist back", "wrist",      "palm"};
  l.jointFingers = {F::Little, F::Little, F::Ring,  F::Ring,  F::Middle, F::Middle, F::Index,
                    F::Index,  F::Thumb,  F::Thumb, F::Thumb, F::Palm,   F::Palm,   F::Palm};
  l.bones = {{13, 1}, {1, 0},   {13, 3}, {3, 2}, {13, 5},  {5, 4},  {13, 7},
             {7, 6},  {13, 10}, {10, 9}, {9, 8}, {13, 11}, {13, 12}};
  l.centreJoints = allJoints(14);  // the official NYU centre: mean of all 14
  return l;
}

JointLayout makeIcvl16() {
  JointLayout l;
  l.name = "icvl16";
  l.jointNames = {"palm"};
  l.jointFingers = {F::Palm};
  const char* fingers[] = {"thumb", "index", "middle", "ring", "little"};
  const F ids[] = {F::Thumb, F::Index, F::Middle, F::Ring, F::Little};
  for (int f = 0; f < 5; ++f) {
    for (const char* part : {" root", " mid", " tip"}) {
      l.jointNames.push_back(std::string(fingers[f]) + part);
      l.jointFingers.push_back(ids[f]);
    }
    const int root = 1 + 3 * f;
    l.bones.insert(l.bones.end(), {{0, root}, {root, root + 1}, {root + 1, root + 2}});
  }
  l.centreJoints = {0, 1, 3, 4, 6, 7, 9, 10, 12, 13, 15};  // palm + each finger's root and tip
  return l;
}

JointLayout makeHands2019() {
  JointLayout l;
  l.name = "hands2019";
  const char* letters[] = {"T", "I", "M", "R", "P"};
  const F ids[] = {F::Thumb, F::Index, F::Middle, F::Ring, F::Little};
  l.jointNames = {"Wrist"};
  l.jointFingers = {F::Palm};
  for (int f = 0; f < 5; ++f) {
    l.jointNames.push_back(std::string(letters[f]) + "MCP");
    l.jointFingers.push_back(ids[f]);
  }
  for (int f = 0; f < 5; ++f) {
    for (const char* part : {"PIP", "DIP", "TIP"}) {
      l.jointNames.push_back(std::string(letters[f]) + part);
      l.jointFingers.push_back(ids[f]);
    }
    const int mcp = 1 + f, pip = 6 + 3 * f;
    l.bones.insert(l.bones.end(), {{0, mcp}, {mcp, pip}, {pip, pip + 1}, {pip + 1, pip + 2}});
  }
  // The official feeder centres Hands2019 on its bounding boxes; from joints we use the mean of all 21.
  l.centreJoints = allJoints(21);
  return l;
}

JointLayout makeHandView21() {
  JointLayout l;
  l.name = "handview21";
  l.jointNames = {"wrist"};
  l.jointFingers = {F::Palm};
  const char* fingers[] = {"thumb", "index", "middle", "ring", "little"};
  const F ids[] = {F::Thumb, F::Index, F::Middle, F::Ring, F::Little};
  for (int f = 0; f < 5; ++f) {
    const bool thumb = f == 0;
    for (const char* part : {thumb ? " CMC" : " MCP", thumb ? " MCP" : " PIP", thumb ? " IP" : " DIP", " tip"}) {
      l.jointNames.push_back(std::string(fingers[f]) + part);
      l.jointFingers.push_back(ids[f]);
    }
    const int base = 1 + 4 * f;
    l.bones.insert(l.bones.end(), {{0, base}, {base, base + 1}, {base + 1, base + 2}, {base + 2, base + 3}});
  }
  l.centreJoints = allJoints(21);
  return l;
}

}  // namespace

Eigen::Vector3d JointLayout::centreFromJoints(const Eigen::MatrixX3d& jointsMm) const {
  if (jointsMm.rows() != jointCount()) {
    throw Error("joint layout " + name + " has " + std::to_string(jointCount()) + " joints, the data has " +
                std::to_string(jointsMm.rows()));
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int j : centreJoints) sum += jointsMm.row(j).transpose();
  return sum / static_cast<double>(centreJoints.size());
}

const std::vector<int>& JointLayout::nyu36ToNyu14() {
  static const std::vector<int> joints = {0, 3, 6, 9, 12, 15, 18, 21, 24, 25, 27, 30, 31, 32};
  return joints;
}

const JointLayout& JointLayout::nyu14() {
  static const JointLayout l = makeNyu14();
  return l;
}
const JointLayout& JointLayout::icvl16() {
  static const JointLayout l = makeIcvl16();
  return l;
}
const JointLayout& JointLayout::hands2019() {
  static const JointLayout l = makeHands2019();
  return l;
}
const JointLayout& JointLayout::handView21() {
  static const JointLayout l = makeHandView21();
  return l;
}

const JointLayout& JointLayout::byName(const std::string& name) {
  for (const JointLayout* l : {&nyu14(), &icvl16(), &hands2019(), &handView21()}) {
    if (l->name == name) return *l;
  }
  throw Error("unknown joint layout '" + name + "' (known: nyu14, icvl16, hands2019, handview21)");
}

const std::array<int, 21>& JointLayout::hands2019ToHandView21() {
  // File order: wrist, 5 MCPs (T I M R P), then PIP DIP TIP per finger; the thumb's MCP/PIP/DIP
  // are anatomically its CMC/MCP/IP.
  static const std::array<int, 21> map = {0, 1, 6, 7, 8, 2, 9, 10, 11, 3, 12, 13, 14, 4, 15, 16, 17, 5, 18, 19, 20};
  return map;
}

std::array<unsigned char, 3> fingerColour(Finger finger) {
  switch (finger) {
    case Finger::Thumb:
      return {230, 60, 60};
    case Finger::Index:
      return {240, 170, 40};
    case Finger::Middle:
      return {60, 190, 80};
    case Finger::Ring:
      return {50, 140, 230};
    case Finger::Little:
      return {170, 80, 220};
    case Finger::Palm:
      return {200, 200, 200};
  }
  return {200, 200, 200};
}

}  // namespace hv
