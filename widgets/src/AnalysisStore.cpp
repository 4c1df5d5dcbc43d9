// The per-frame analyses of the whole recording: in memory, or in analysis files read when asked for.
#include "hv/widgets/AnalysisStore.h"

#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"
#include "hv/widgets/BackgroundTask.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv::widgets {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kNearBlock = 64;     // frames read from a file around the one asked for
constexpr int kChunkFrames = 256;  // frames a snapshot reads from a file at a time (the file's chunk)

bool sameSelection(const SelectionOptions& a, const SelectionOptions& b) {
  return a.selector == b.selector && a.views == b.views && a.fusion == b.fusion && a.randomSeed == b.randomSeed;
}
}  // namespace

struct AnalysisStore::Summary {
  SelectionOptions options;
  int joints = 0;
  std::vector<double> errors;  // per frame, NaN where unknown
  std::vector<double> fused;   // per frame joints x 3 (row-major), NaN where unknown
  long revision = 0;           // bumped by every change, for the evaluation below
  std::optional<MethodEvaluation> evaluation;
  long evaluationRevision = -1;
  std::string evaluationMethod;

  Summary(const SelectionOptions& o, int frames, int j)
      : options(o),
        joints(j),
        errors(static_cast<size_t>(frames), kNaN),
        fused(static_cast<size_t>(frames) * static_cast<size_t>(j) * 3, kNaN) {}

  // Frame `index` under the summary's selection, with the same steps as AnalysedFrame::errorMm.
  void fill(int index, const AnalysedFrame* frame) {
    const size_t i = static_cast<size_t>(index), j = static_cast<size_t>(joints);
    errors[i] = kNaN;
    std::fill(fused.begin() + static_cast<long>(i * j * 3), fused.begin() + static_cast<long>((i + 1) * j * 3), kNaN);
    ++revision;
    if (!frame || !frame->ok()) return;
    try {
      const Estimate estimate = select(frame->analysis, options);
      if (estimate.xyzMm.rows() == joints) {
        for (Eigen::Index r = 0; r < joints; ++r)
          for (int c = 0; c < 3; ++c)
            fused[(i * j + static_cast<size_t>(r)) * 3 + static_cast<size_t>(c)] = estimate.xyzMm(r, c);
      }
      if (frame->truthXyzMm) errors[i] = (estimate.xyzMm - *frame->truthXyzMm).rowwise().norm().mean();
    } catch (const Error&) {
    }
  }
  // Frame `index`'s fused joints, or nothing where unknown.
  std::optional<Eigen::MatrixX3d> pose(int index) const {
    const size_t at = static_cast<size_t>(index) * static_cast<size_t>(joints) * 3;
    if (joints == 0 || std::isnan(fused[at])) return std::nullopt;
    Eigen::MatrixX3d m(joints, 3);
    for (Eigen::Index r = 0; r < joints; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = fused[at + static_cast<size_t>(r) * 3 + static_cast<size_t>(c)];
    return m;
  }
};

AnalysisStore::AnalysisStore() = default;
AnalysisStore::~AnalysisStore() = default;

void AnalysisStore::reset(int frames) {
  std::lock_guard lock(mutex_);
  const size_t n = static_cast<size_t>(std::max(0, frames));
  memory_.assign(n, nullptr);
  replaced_.clear();
  files_.clear();
  file_.assign(n, -1);
  slot_.assign(n, -1);
  failed_.assign(n, 0);
  kept_ = inFiles_ = joints_ = 0;
  truth_.clear();
  near_.clear();
  nearOrder_.clear();
  summary_.reset();
  putDuringSummary_.clear();
  ++generation_;
  ++revision_;
}

int AnalysisStore::frameCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(memory_.size());
}

void AnalysisStore::put(AnalysedFrame frame) {
  auto kept = std::make_shared<const AnalysedFrame>(std::move(frame));
  std::lock_guard lock(mutex_);
  const int index = kept->frame;
  if (index < 0 || index >= static_cast<int>(memory_.size())) return;  // another recording's
  const size_t i = static_cast<size_t>(index);
  const int rows =
      kept->ok() && !kept->analysis.views.empty() ? static_cast<int>(kept->analysis.views[0].xyzMm.rows()) : 0;
  if (joints_ == 0 && rows > 0) joints_ = rows;
  if (truth_.empty() && joints_ > 0) truth_.assign(memory_.size() * static_cast<size_t>(joints_) * 3, kNaN);
  std::shared_ptr<const AnalysedFrame>& slot = memory_[i];
  if (slot)
    replaced_.push_back(std::move(slot));
  else if (file_[i] < 0)
    ++kept_;
  if (file_[i] >= 0) {
    file_[i] = -1;
    --inFiles_;
  }
  slot = kept;
  failed_[i] = kept->ok() ? 0 : 1;
  if (!truth_.empty()) {
    const size_t j = static_cast<size_t>(joints_);
    const bool truth = kept->truthXyzMm && kept->truthXyzMm->rows() == joints_;
    for (size_t r = 0; r < j; ++r)
      for (size_t c = 0; c < 3; ++c)
        truth_[(i * j + r) * 3 + c] =
            truth ? (*kept->truthXyzMm)(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) : kNaN;
  }
  summariseLocked(index, kept.get());
  if (summarising_ > 0) putDuringSummary_.push_back(index);
  ++revision_;
}

void AnalysisStore::summariseLocked(int index, const AnalysedFrame* frame) {
  if (!summary_) return;
  if (summary_->joints != joints_) {
    // The first frame with joints came after the summary began: its poses start now, all unknown.
    summary_->joints = joints_;
    summary_->fused.assign(memory_.size() * static_cast<size_t>(joints_) * 3, kNaN);
  }
  summary_->fill(index, frame);
}

void AnalysisStore::attach(std::shared_ptr<const AnalysisFileReader> file) {
  const AnalysisFileHeader& header = file->header();
  const int n = file->size(), joints = header.joints;
  // What every frame of the file needs at once, a few columns, read before the store is locked.
  const std::vector<std::string> errors = file->readErrors(0, n);
  const std::vector<double> truth = file->readNumbers("truth_xyz_mm", 0, n);
  const SelectionOptions selection = header.selection();
  std::vector<double> fused, fusedErrors;
  bool sameAsSummary = false;
  {
    std::lock_guard lock(mutex_);
    sameAsSummary = !summary_ || sameSelection(summary_->options, selection);
  }
  if (sameAsSummary) {
    fused = file->readNumbers("xyz_mm", 0, n);
    fusedErrors = file->readNumbers("error_mm", 0, n);
  }
  std::lock_guard lock(mutex_);
  if (joints_ != 0 && joints_ != joints)
    throw Error(file->path() + ": holds " + std::to_string(joints) + " joints a frame, the frames kept " +
                std::to_string(joints_));
  joints_ = joints;
  const size_t frames = memory_.size(), j = static_cast<size_t>(joints);
  if (truth_.empty()) truth_.assign(frames * j * 3, kNaN);
  if (summary_ && !sameSelection(summary_->options, selection)) summary_.reset();  // to be summarised anew
  if (sameAsSummary && !summary_) summary_ = std::make_shared<Summary>(selection, static_cast<int>(frames), joints);
  if (summary_ && summary_->joints != joints) {
    summary_->joints = joints;
    summary_->fused.assign(frames * j * 3, kNaN);
  }
  files_.push_back(file);
  const short which = static_cast<short>(files_.size() - 1);
  for (int k = 0; k < n; ++k) {
    const int index = file->frameAt(k);
    if (index < 0 || index >= static_cast<int>(frames)) continue;  // the caller refuses such files
    const size_t i = static_cast<size_t>(index), at = static_cast<size_t>(k) * j * 3;
    if (memory_[i]) {
      replaced_.push_back(std::move(memory_[i]));
      memory_[i] = nullptr;
    } else if (file_[i] < 0) {
      ++kept_;
    }
    if (file_[i] < 0) ++inFiles_;
    file_[i] = which;
    slot_[i] = k;
    near_.erase(index);
    failed_[i] = errors[static_cast<size_t>(k)].empty() ? 0 : 1;
    std::copy(truth.begin() + static_cast<long>(at), truth.begin() + static_cast<long>(at + j * 3),
              truth_.begin() + static_cast<long>(i * j * 3));
    if (summary_) {
      const bool ok = !failed_[i];
      summary_->errors[i] = ok ? fusedErrors[static_cast<size_t>(k)] : kNaN;
      for (size_t c = 0; c < j * 3; ++c) summary_->fused[i * j * 3 + c] = ok ? fused[at + c] : kNaN;
    }
  }
  nearOrder_.remove_if([this](int index) { return !near_.count(index); });
  if (summary_) ++summary_->revision;
  ++generation_;
  ++revision_;
}

std::shared_ptr<const AnalysedFrame> AnalysisStore::readNear(int index) const {
  const size_t i = static_cast<size_t>(index);
  const AnalysisFileReader& file = *files_[static_cast<size_t>(file_[i])];
  const int first = slot_[i] - slot_[i] % kNearBlock, count = std::min(kNearBlock, file.size() - first);
  std::vector<AnalysedFrame> block;
  try {
    block = file.read(first, count);
  } catch (const Error&) {
    return nullptr;  // the file went or was damaged since it was opened: the frame counts as unknown
  }
  std::shared_ptr<const AnalysedFrame> asked;
  for (int k = 0; k < count; ++k) {
    const int at = file.frameAt(first + k);
    if (at < 0 || at >= static_cast<int>(memory_.size())) continue;
    const size_t a = static_cast<size_t>(at);
    if (memory_[a] || file_[a] != file_[i] || slot_[a] != first + k || near_.count(at)) continue;
    auto kept = std::make_shared<const AnalysedFrame>(std::move(block[static_cast<size_t>(k)]));
    if (at == index) asked = kept;
    near_.emplace(at, std::move(kept));
    nearOrder_.push_front(at);
  }
  while (static_cast<int>(nearOrder_.size()) > kNearFrames) {
    if (nearOrder_.back() != index) near_.erase(nearOrder_.back());
    nearOrder_.pop_back();
  }
  return asked;
}

std::shared_ptr<const AnalysedFrame> AnalysisStore::get(int index) const {
  std::lock_guard lock(mutex_);
  if (index < 0 || index >= static_cast<int>(memory_.size())) return nullptr;
  const size_t i = static_cast<size_t>(index);
  if (memory_[i]) return memory_[i];
  if (file_[i] < 0) return nullptr;
  const auto it = near_.find(index);
  if (it != near_.end()) {
    nearOrder_.remove(index);
    nearOrder_.push_front(index);
    return it->second;
  }
  return readNear(index);
}

const FrameAnalysis* AnalysisStore::analysis(int index) const {
  const std::shared_ptr<const AnalysedFrame> f = get(index);
  return f && f->ok() ? &f->analysis : nullptr;  // held by the store (see the header)
}

bool AnalysisStore::has(int index) const {
  std::lock_guard lock(mutex_);
  if (index < 0 || index >= static_cast<int>(memory_.size())) return false;
  return memory_[static_cast<size_t>(index)] || file_[static_cast<size_t>(index)] >= 0;
}

int AnalysisStore::keptCount() const {
  std::lock_guard lock(mutex_);
  return kept_;
}

int AnalysisStore::fileFrameCount() const {
  std::lock_guard lock(mutex_);
  return inFiles_;
}

std::vector<int> AnalysisStore::missing() const {
  std::lock_guard lock(mutex_);
  std::vector<int> out;
  for (size_t i = 0; i < memory_.size(); ++i) {
    if (!memory_[i] && file_[i] < 0) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<std::shared_ptr<const AnalysedFrame>> AnalysisStore::frames() const {
  const Snapshot s = snapshot();
  std::vector<std::shared_ptr<const AnalysedFrame>> out;
  out.reserve(static_cast<size_t>(s.keptCount()));
  for (int i = 0; i < s.frameCount(); ++i) {
    if (auto f = s.get(i)) out.push_back(std::move(f));
  }
  return out;
}

long AnalysisStore::revision() const {
  std::lock_guard lock(mutex_);
  return revision_;
}

AnalysisStore::Snapshot AnalysisStore::snapshotLocked() const {
  Snapshot s;
  s.memory_ = memory_;
  s.files_ = files_;
  s.file_ = file_;
  s.slot_ = slot_;
  s.kept_ = kept_;
  s.joints_ = joints_;
  return s;
}

AnalysisStore::Snapshot AnalysisStore::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshotLocked();
}

std::shared_ptr<const AnalysedFrame> AnalysisStore::Snapshot::get(int index) const {
  if (index < 0 || index >= frameCount()) return nullptr;
  const size_t i = static_cast<size_t>(index);
  if (memory_[i]) return memory_[i];
  if (file_[i] < 0) return nullptr;
  const int slot = slot_[i];
  if (file_[i] != chunkFile_ || slot < chunkFirst_ || slot >= chunkFirst_ + static_cast<int>(chunk_.size())) {
    const AnalysisFileReader& file = *files_[static_cast<size_t>(file_[i])];
    chunk_.clear();
    chunkFile_ = file_[i];
    chunkFirst_ = slot - slot % kChunkFrames;
    try {
      chunk_ = file.read(chunkFirst_, std::min(kChunkFrames, file.size() - chunkFirst_));
    } catch (const Error&) {
      chunkFile_ = -1;
      return nullptr;
    }
  }
  return std::make_shared<const AnalysedFrame>(chunk_[static_cast<size_t>(slot - chunkFirst_)]);
}

// ---- the summary

void AnalysisStore::summarise(const SelectionOptions& options, TaskProgress* progress) {
  Snapshot snap;
  long generation = 0;
  {
    std::lock_guard lock(mutex_);
    snap = snapshotLocked();
    generation = generation_;
    ++summarising_;
  }
  auto summary = std::make_shared<Summary>(options, snap.frameCount(), snap.joints());
  if (progress) progress->setTotal(snap.frameCount());
  bool cancelled = false;
  for (int i = 0; i < snap.frameCount(); ++i) {
    if (progress && progress->cancelled()) {
      cancelled = true;
      break;
    }
    if (const auto f = snap.get(i)) summary->fill(i, f.get());
    if (progress) progress->advance();
  }
  std::lock_guard lock(mutex_);
  std::vector<int> meanwhile;
  if (--summarising_ == 0)
    meanwhile.swap(putDuringSummary_);
  else
    meanwhile = putDuringSummary_;
  if (cancelled || generation != generation_) return;
  if (summary->joints != joints_) {
    summary->joints = joints_;
    summary->fused.assign(memory_.size() * static_cast<size_t>(joints_) * 3, kNaN);
  }
  for (int index : meanwhile) summary->fill(index, memory_[static_cast<size_t>(index)].get());
  summary_ = std::move(summary);
}

bool AnalysisStore::summarised(const SelectionOptions& options) const {
  std::lock_guard lock(mutex_);
  return summary_ && sameSelection(summary_->options, options);
}

bool AnalysisStore::summaryIsSlow() const {
  std::lock_guard lock(mutex_);
  return inFiles_ > kSlowSummary;
}

std::shared_ptr<AnalysisStore::Summary> AnalysisStore::summaryFor(const SelectionOptions& options) const {
  {
    std::lock_guard lock(mutex_);
    if (summary_ && sameSelection(summary_->options, options)) return summary_;
    if (inFiles_ > kSlowSummary) return nullptr;
  }
  const_cast<AnalysisStore*>(this)->summarise(options);
  std::lock_guard lock(mutex_);
  return summary_ && sameSelection(summary_->options, options) ? summary_ : nullptr;
}

std::vector<double> AnalysisStore::frameErrors(const SelectionOptions& options) const {
  const std::shared_ptr<Summary> summary = summaryFor(options);
  std::lock_guard lock(mutex_);  // workers change it in place
  if (!summary || summary->errors.size() != memory_.size()) return std::vector<double>(memory_.size(), kNaN);
  return summary->errors;
}

std::optional<MethodEvaluation> AnalysisStore::evaluation(const SelectionOptions& options,
                                                          const std::string& method) const {
  const std::shared_ptr<Summary> summary = summaryFor(options);
  std::lock_guard lock(mutex_);
  if (!summary || summary->joints == 0 || summary->errors.size() != memory_.size()) return std::nullopt;
  if (summary->evaluationRevision == summary->revision && summary->evaluationMethod == method)
    return summary->evaluation;
  std::vector<Eigen::MatrixX3d> truth, predicted;
  const size_t j = static_cast<size_t>(joints_);
  for (int i = 0; i < static_cast<int>(memory_.size()); ++i) {
    const size_t at = static_cast<size_t>(i) * j * 3;
    if (failed_[static_cast<size_t>(i)] || truth_.size() < at + j * 3 || std::isnan(truth_[at])) continue;
    std::optional<Eigen::MatrixX3d> pose = summary->pose(i);
    if (!pose) continue;
    Eigen::MatrixX3d t(static_cast<Eigen::Index>(j), 3);
    for (size_t r = 0; r < j; ++r)
      for (size_t c = 0; c < 3; ++c)
        t(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = truth_[at + r * 3 + c];
    truth.push_back(std::move(t));
    predicted.push_back(std::move(*pose));
  }
  summary->evaluation =
      truth.empty() ? std::nullopt : std::optional<MethodEvaluation>(Evaluation::evaluate(method, truth, predicted));
  summary->evaluationRevision = summary->revision;
  summary->evaluationMethod = method;
  return summary->evaluation;
}

std::vector<double> AnalysisStore::differences(const AnalysisStore& other, const SelectionOptions& options) const {
  std::vector<double> out(static_cast<size_t>(frameCount()), kNaN);
  const std::shared_ptr<Summary> theirs = other.summaryFor(options);
  if (!theirs) return out;
  std::vector<double> theirPoses;
  int theirJoints = 0;
  {
    std::lock_guard lock(other.mutex_);
    theirPoses = theirs->fused;
    theirJoints = theirs->joints;
  }
  const std::shared_ptr<Summary> ours = summaryFor(options);
  std::lock_guard lock(mutex_);
  if (!ours || ours->joints != theirJoints || theirJoints == 0 || theirPoses.size() != ours->fused.size()) return out;
  const size_t j = static_cast<size_t>(theirJoints);
  for (size_t i = 0; i < out.size(); ++i) {
    const std::optional<Eigen::MatrixX3d> a = ours->pose(static_cast<int>(i));
    if (!a || std::isnan(theirPoses[i * j * 3])) continue;
    Eigen::MatrixX3d b(static_cast<Eigen::Index>(j), 3);
    for (size_t r = 0; r < j; ++r)
      for (size_t c = 0; c < 3; ++c)
        b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = theirPoses[(i * j + r) * 3 + c];
    out[i] = (*a - b).rowwise().norm().mean();
  }
  return out;
}

}  // namespace hv::widgets
