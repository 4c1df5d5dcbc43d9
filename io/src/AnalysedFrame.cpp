// Keeping a frame's analysis as numbers, and the results, errors and pixels that follow from them.
#include "hv/io/AnalysedFrame.h"

#include "hv/core/Error.h"
#include "hv/core/HandCrop.h"
#include "hv/core/ViewGeometry.h"
#include "hv/core/ViewRenderer.h"
#include "hv/core/VirtualCameraRig.h"

#include <vector>

namespace hv {

AnalysedFrame AnalysedFrame::keep(int frame, std::string name, FrameAnalysis analysis,
                                  std::optional<Eigen::MatrixX3d> truthXyzMm) {
  AnalysedFrame f;
  f.frame = frame;
  f.name = std::move(name);
  f.analysis = std::move(analysis);
  f.analysis.renderedViewsMm.clear();
  f.analysis.renderedViewsMm.shrink_to_fit();
  f.analysis.crop.depthMm.clear();
  f.analysis.crop.depthMm.shrink_to_fit();
  f.truthXyzMm = std::move(truthXyzMm);
  return f;
}

AnalysedFrame AnalysedFrame::failed(int frame, std::string name, std::string error) {
  AnalysedFrame f;
  f.frame = frame;
  f.name = std::move(name);
  f.error = error.empty() ? std::string("no analysis") : std::move(error);
  return f;
}

AnalysedFrame AnalysedFrame::fromResult(const FrameResult& r, const CameraIntrinsics& camera,
                                        const Eigen::Vector3d& cubeMm, std::optional<Eigen::MatrixX3d> truthXyzMm) {
  if (!r.ok()) return failed(r.frame, r.name, r.error);
  const size_t views = VirtualCameraRig::kGridViews;
  if (r.teacherLogits.size() != views || r.viewXyzMm.size() != views)
    throw Error(r.name + ": holds no full analysis (all 25 views' joints and logits): write it with analyze --full");
  AnalysedFrame f;
  f.frame = r.frame;
  f.name = r.name;
  FrameAnalysis& a = f.analysis;
  a.intrinsics = camera;
  a.crop.centreUvd = r.centreUvd;
  a.crop.centreXyzMm = camera.uvdToXyz(r.centreUvd);
  a.crop.cubeMm = cubeMm;
  a.teacherLogits = r.teacherLogits;
  a.uniformTeacherLogits = r.uniformTeacherLogits;
  a.uniformTeacherLogits[static_cast<int>(views)] = r.teacherLogits;  // the teacher over all 25 is uniform-25
  if (r.studentLogits.size() == views) a.studentLogits = r.studentLogits;
  for (const Eigen::MatrixX3d& m : r.viewXyzMm) a.views.push_back(ViewJoints{Eigen::MatrixX3d(), m});
  f.truthXyzMm = std::move(truthXyzMm);
  return f;
}

std::map<int, std::vector<double>> AnalysedFrame::uniformBelow25(const FrameAnalysis& analysis) {
  std::map<int, std::vector<double>> below = analysis.uniformTeacherLogits;
  below.erase(VirtualCameraRig::kGridViews);
  return below;
}

FrameResult AnalysedFrame::result(const SelectionOptions& selection, bool full) const {
  FrameResult r;
  r.frame = frame;
  r.name = name;
  if (!ok()) {
    r.error = error;
    return r;
  }
  // The same steps as RecordingAnalyzer::finish, so that a kept frame gives what a fresh analysis gives.
  const Estimate estimate = select(analysis, selection);
  r.centreUvd = analysis.crop.centreUvd;
  r.views = estimate.views;
  r.weights = estimate.weights;
  r.xyzMm = estimate.xyzMm;
  if (truthXyzMm) r.errorMm = (estimate.xyzMm - *truthXyzMm).rowwise().norm().mean();
  if (full) {
    r.teacherLogits = analysis.teacherLogits;
    r.studentLogits = analysis.studentLogits;
    r.uniformTeacherLogits = uniformBelow25(analysis);
    for (const ViewJoints& v : analysis.views) r.viewXyzMm.push_back(v.xyzMm);
  }
  return r;
}

std::optional<double> AnalysedFrame::errorMm(const SelectionOptions& selection) const {
  if (!ok() || !truthXyzMm) return std::nullopt;
  try {
    return (select(analysis, selection).xyzMm - *truthXyzMm).rowwise().norm().mean();
  } catch (const Error&) {
    return std::nullopt;
  }
}

FrameAnalysis AnalysedFrame::rerender(const DepthFrame& depth, const CropOutlierFilterOptions& prefilter) const {
  if (!ok()) throw Error(name + ": " + error);
  FrameAnalysis a = analysis;
  a.crop = HandCrop::fromFrame(depth, analysis.crop.centreUvd, analysis.crop.cubeMm);
  CropOutlierFilter::apply(a.crop, depth.intrinsics, prefilter);
  const ViewGeometry geometry(a.crop, a.intrinsics, VirtualCameraRig::grid25());
  const int views = geometry.viewCount();
  std::vector<ViewRenderParams> params;
  for (int v = 0; v < views; ++v) params.push_back(geometry.renderParams(v));
  a.renderedViewsMm.assign(static_cast<size_t>(views) * HandCrop::kSize * HandCrop::kSize, 0);
  ViewRenderer::renderCpu(a.crop.depthMm.data(), 1, params.data(), views, a.renderedViewsMm.data());
  for (int v = 0; v < static_cast<int>(a.views.size()); ++v) {
    ViewJoints& joints = a.views[static_cast<size_t>(v)];
    if (joints.uvdCrop.rows() == joints.xyzMm.rows()) continue;
    joints.uvdCrop.resize(joints.xyzMm.rows(), 3);
    for (Eigen::Index j = 0; j < joints.xyzMm.rows(); ++j)
      joints.uvdCrop.row(j) = geometry.originalXyzToCrop(v, joints.xyzMm.row(j).transpose()).transpose();
  }
  return a;
}

}  // namespace hv
