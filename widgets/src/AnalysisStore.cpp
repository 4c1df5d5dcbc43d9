// The per-frame analyses of the whole recording.
#include "hv/widgets/AnalysisStore.h"

#include "hv/core/Error.h"

#include <limits>

namespace hv::widgets {

void AnalysisStore::reset(int frames) {
  std::lock_guard lock(mutex_);
  frames_.assign(static_cast<size_t>(std::max(0, frames)), nullptr);
  replaced_.clear();
  kept_ = 0;
  ++revision_;
}

int AnalysisStore::frameCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(frames_.size());
}

void AnalysisStore::put(AnalysedFrame frame) {
  auto kept = std::make_shared<const AnalysedFrame>(std::move(frame));
  std::lock_guard lock(mutex_);
  if (kept->frame < 0 || kept->frame >= static_cast<int>(frames_.size())) return;  // another recording's
  std::shared_ptr<const AnalysedFrame>& slot = frames_[static_cast<size_t>(kept->frame)];
  if (slot)
    replaced_.push_back(std::move(slot));
  else
    ++kept_;
  slot = std::move(kept);
  ++revision_;
}

const AnalysedFrame* AnalysisStore::get(int index) const {
  std::lock_guard lock(mutex_);
  if (index < 0 || index >= static_cast<int>(frames_.size())) return nullptr;
  return frames_[static_cast<size_t>(index)].get();
}

const FrameAnalysis* AnalysisStore::analysis(int index) const {
  const AnalysedFrame* f = get(index);
  return f && f->ok() ? &f->analysis : nullptr;
}

int AnalysisStore::keptCount() const {
  std::lock_guard lock(mutex_);
  return kept_;
}

std::vector<int> AnalysisStore::missing() const {
  std::lock_guard lock(mutex_);
  std::vector<int> out;
  for (size_t i = 0; i < frames_.size(); ++i) {
    if (!frames_[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<std::shared_ptr<const AnalysedFrame>> AnalysisStore::frames() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<const AnalysedFrame>> out;
  out.reserve(static_cast<size_t>(kept_));
  for (const auto& f : frames_) {
    if (f) out.push_back(f);
  }
  return out;
}

long AnalysisStore::revision() const {
  std::lock_guard lock(mutex_);
  return revision_;
}

namespace {
bool sameSelection(const SelectionOptions& a, const SelectionOptions& b) {
  return a.selector == b.selector && a.views == b.views && a.fusion == b.fusion && a.randomSeed == b.randomSeed;
}
}  // namespace

std::vector<double> AnalysisStore::frameErrors(const SelectionOptions& options) const {
  const long revision = this->revision();
  {
    std::lock_guard lock(mutex_);
    if (errorsOptions_ && sameSelection(*errorsOptions_, options) && errorsRevision_ == revision) return errors_;
  }
  const auto kept = frames();
  std::vector<double> out(static_cast<size_t>(frameCount()), std::numeric_limits<double>::quiet_NaN());
  for (const auto& f : kept) {
    if (const std::optional<double> e = f->errorMm(options)) out[static_cast<size_t>(f->frame)] = *e;
  }
  std::lock_guard lock(mutex_);
  errorsOptions_ = options;
  errorsRevision_ = revision;
  errors_ = out;
  return out;
}

std::optional<MethodEvaluation> AnalysisStore::evaluation(const SelectionOptions& options,
                                                          const std::string& method) const {
  std::vector<Eigen::MatrixX3d> truth, predicted;
  for (const auto& f : frames()) {
    if (!f->ok() || !f->truthXyzMm) continue;
    try {
      predicted.push_back(select(f->analysis, options).xyzMm);
    } catch (const Error&) {
      continue;
    }
    truth.push_back(*f->truthXyzMm);
  }
  if (truth.empty()) return std::nullopt;
  return Evaluation::evaluate(method, truth, predicted);
}

}  // namespace hv::widgets
