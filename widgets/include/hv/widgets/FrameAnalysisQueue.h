// Analyses frames of the open recording off the GUI thread, one at a time, the newest request winning,
// through the same RecordingAnalyzer as `handview analyze`; the visited frames' full analyses are kept
// (bounded: each holds its 25 rendered views), so that a change of N, selector or fusion re-selects at once.
#pragma once

#include "hv/core/FrameAnalysis.h"
#include "hv/core/Pipeline.h"
#include "hv/io/RecordingSource.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <list>
#include <map>
#include <memory>
#include <optional>

namespace hv {
class RecordingAnalyzer;
}

namespace hv::widgets {

class FrameAnalysisQueue : public QObject {
  Q_OBJECT

 public:
  explicit FrameAnalysisQueue(QObject* parent = nullptr);
  ~FrameAnalysisQueue() override;

  // What the analyses run on; forgets every analysis. Null: nothing to analyse.
  void reset(std::shared_ptr<const Pipeline> pipeline, std::shared_ptr<const RecordingSource> recording);
  // Frame `index`: analysisReady(index) at once when it is kept, else once the worker has it.
  void request(int index);
  const FrameAnalysis* analysis(int index) const;
  QString failure(int index) const;  // why frame `index` has no analysis, or empty
  bool busy() const { return watcher_.isRunning(); }

  static constexpr int kCacheFrames = 24;  // ~3.4 MB each (the 25 rendered views)

 signals:
  void analysisReady(int index);
  void analysisFailed(int index, const QString& message);
  void busyChanged(bool busy);

 private:
  struct Outcome {
    std::shared_ptr<FrameAnalysis> analysis;
    std::string error;
  };
  void start(int index);
  void finished();

  std::shared_ptr<const Pipeline> pipeline_;
  std::shared_ptr<const RecordingSource> recording_;
  std::shared_ptr<RecordingAnalyzer> analyzer_;  // used by one worker at a time
  QFutureWatcher<Outcome> watcher_;
  int running_ = -1;
  std::optional<int> pending_;
  std::map<int, std::shared_ptr<FrameAnalysis>> cache_;
  std::map<int, QString> failures_;
  std::list<int> recent_;  // most recent first
  int generation_ = 0, runningGeneration_ = 0;
};

}  // namespace hv::widgets
