// Runs the networks off the GUI thread: one analysis at a time, the newest request wins, visited frames
// cached (bounded), so that changing N, selector or fusion re-selects instantly from the cache.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"

#include <Eigen/Core>
#include <QFutureWatcher>
#include <QObject>
#include <list>
#include <map>
#include <memory>
#include <optional>

namespace hv::studio {

class AnalysisController : public QObject {
  Q_OBJECT

 public:
  explicit AnalysisController(QObject* parent = nullptr);
  ~AnalysisController() override;

  // The bundled model ($HANDVIEW_MODEL, else models/handview-synth-r18), or random weights said plainly.
  void loadDefaultModel();
  // Throws hv::Error naming the folder; the previous model stays then.
  void loadModel(const QString& directory);
  const ModelBundle* bundle() const { return bundle_.get(); }
  std::shared_ptr<const Pipeline> pipeline() const { return pipeline_; }
  QString modelDescription() const;

  // Analyses `frame` around `centreUvd` unless frame `index` is cached; analysisReady(index) follows.
  void request(int index, const DepthFrame& frame, const Eigen::Vector3d& centreUvd);
  const FrameAnalysis* analysis(int index) const;
  bool busy() const { return watcher_.isRunning(); }
  void clear();  // a new recording or model: forget the cache

  static constexpr int kCacheFrames = 24;  // ~3.4 MB each (the 25 rendered views)

 signals:
  void analysisReady(int index);
  void analysisFailed(int index, const QString& message);
  void busyChanged(bool busy);
  void modelChanged();

 private:
  struct Request {
    int index;
    DepthFrame frame;
    Eigen::Vector3d centre;
  };
  void start(Request request);
  void finished();
  void setBundle(std::shared_ptr<ModelBundle> bundle);

  std::shared_ptr<ModelBundle> bundle_;
  std::shared_ptr<Pipeline> pipeline_;
  QFutureWatcher<std::shared_ptr<FrameAnalysis>> watcher_;
  int running_ = -1;
  std::shared_ptr<std::string> runningError_;
  std::optional<Request> pending_;
  std::map<int, std::shared_ptr<FrameAnalysis>> cache_;
  std::list<int> recent_;  // most recent first
  int generation_ = 0, runningGeneration_ = 0;
};

}  // namespace hv::studio
