// What the studio has open, in one place that every widget observes: the recording and its current
// frame, the model and its pipeline, the frames' analyses, the all-frames sweep, the selection options,
// the annotations with their undo stack and the results imported for comparison.
#pragma once

#include "hv/core/DepthFrame.h"
#include "hv/core/Evaluation.h"
#include "hv/core/FrameAnalysis.h"
#include "hv/core/ModelBundle.h"
#include "hv/core/Pipeline.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace hv {
class AnalysisFileReader;
}

namespace hv::widgets {

class AnalysisStore;
class AnnotationDocument;
class BackgroundTask;
class FrameAnalysisQueue;
class RecordingSweep;

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(QObject* parent = nullptr);
  ~StudioDocument() override;

  // --- the recording
  // Opens a recording (anything openRecording() reads) at its first frame and its annotations. Throws
  // hv::Error naming the file on failure; what was open stays open then.
  void open(const QString& path);
  // Shows frame `index` (clamped to the recording); throws hv::Error naming a frame that cannot be read.
  void showFrame(int index);
  // showFrame() for the GUI: a frame that cannot be read is reported as problem() instead of thrown.
  void goToFrame(int index);
  // Frame `index` is likely next (playback's): when kept, it is read and its views drawn on a worker now,
  // so that showing it costs the GUI thread little. What is shown is the same either way.
  void prepareFrame(int index);
  // Frame `index`, not shown, analysed now on the worker (playback's next frame, shown once it is):
  // analysisReady(index) or analysisFailed(index) then. The same analysis as showing it would start,
  // in the same order, so the locator follows the hand from frame to frame as it would.
  void analyseFrame(int index);
  bool isOpen() const { return frame_.has_value(); }
  QString path() const { return path_; }
  const RecordingSource* recording() const { return recording_.get(); }
  // For work that must outlive the document's hold on it (a background export while another recording opens).
  std::shared_ptr<const RecordingSource> sharedRecording() const { return recording_; }
  int frameCount() const;
  int frameIndex() const { return frameIndex_; }
  const DepthFrame& frame() const { return *frame_; }
  // The current frame's ground truth when it is in the model's joint layout (what errors are measured against).
  std::optional<Eigen::MatrixX3d> groundTruth() const;

  // --- the model
  // The bundled model ($HANDVIEW_MODEL, else the installed one), or random weights, said plainly.
  void loadDefaultModel();
  // Throws hv::Error naming the folder; the previous model stays then.
  void loadModel(const QString& directory);
  const ModelBundle& bundle() const { return *bundle_; }
  std::shared_ptr<const Pipeline> pipeline() const { return pipeline_; }
  QString modelDescription() const;

  // --- the analyses (one path for every frame: RecordingAnalyzer, as `handview analyze`), kept for the
  // whole recording in the store: a frame analysed once is never analysed again.
  // Frame `index`'s analysis as soon as it is known (at once for every kept frame): with its rendered
  // views for the frames last shown, as numbers only (no renderedViewsMm) for the others; null before.
  const FrameAnalysis* analysis(int index) const;
  // The current frame's, with its rendered views.
  const FrameAnalysis* currentAnalysis() const { return isOpen() ? analysis(frameIndex_) : nullptr; }
  QString analysisFailure(int index) const;
  bool analysed(int index) const;  // kept, as an analysis or a failure
  bool analysing() const;
  // The frame being analysed (not always the one shown: playback's next, analysed first), or -1.
  int analysingFrame() const;
  const AnalysisStore& store() const { return *store_; }
  // The options every analysis of the studio runs with (the command line's defaults).
  const RecordingAnalyzerOptions& analyzerOptions() const;
  // What centres the crops, as `handview analyze --locator NAME` (default, gt, auto, file:PATH): every
  // analysis starts again under it. hv::Error with the reason (an unknown name, a centre file that cannot
  // be read or is too short, gt on a recording without labels); nothing changes then.
  void setLocator(const std::string& name);
  // The user's click on the hand at pixel (u, v) of the current frame: its crop is centred there from
  // now on, and the automatic locator follows the hand from it into the frames after (analysed again).
  void reseedHand(int u, int v);
  bool handSeeded(int index) const;  // whether reseedHand() centred frame `index`
  RecordingSweep* sweep() const { return sweep_; }
  // Analyses the frames not yet kept (resuming a cancelled run); cancelAnalyseAll keeps what finished.
  void analyseAllFrames();
  void cancelAnalyseAll();
  // The analysis cache of this recording and model (empty for random weights, which are not cached);
  // written in the background a moment after frames are kept, and when the document closes (unless most
  // of its frames came from a large results file: that file stays their source then).
  QString cachePath() const { return cachePath_; }
  // Writes the cache now, on this thread.
  void writeCacheNow();
  // While the frames of a large store are selected anew for other selection options (in the background,
  // from their files): how far that is, done of total; nothing when not.
  std::optional<std::pair<int, int>> reselection() const;
  // Fills the store from `handview analyze --full` output (.json, merged shards included, or .h5), so
  // that every frame in it is known without running a network. Throws hv::Error with the reason when the
  // file is of another recording, joint layout or camera, or holds no full analysis; nothing changes then.
  void openResults(const QString& path);
  // Where the kept numbers came from: this studio's analyses, or a results file (model, options, date).
  QString analysisSource() const { return analysisSource_; }

  // --- a second run to compare with (another model, fp16 against fp32, before and after fine-tuning)
  // Loads `path` (as openResults checks it) as the second run; hv::Error with the reason, nothing changed.
  void openSecondRun(const QString& path);
  void closeSecondRun();
  bool hasSecondRun() const { return !secondRunSource_.isEmpty(); }
  QString secondRunSource() const { return secondRunSource_; }
  const AnalysisStore& secondRun() const { return *secondRun_; }
  // The second run's fused estimate of the current frame under the selection options (the scene and the
  // gallery draw it beside ours); nothing without a second run or its analysis of this frame.
  std::optional<Estimate> secondRunEstimate() const;
  // Per frame: the mean distance (mm) between the two runs' fused joints under `options`, NaN where
  // either run lacks the frame.
  std::vector<double> runDifferences(const SelectionOptions& options) const;

  // --- the selection
  const SelectionOptions& selectionOptions() const { return options_; }
  void setSelectionOptions(const SelectionOptions& options);
  bool compareMode() const { return compare_; }
  void setCompareMode(bool on);
  int pickedView() const { return pickedView_; }  // the view shown large and in 3D, or -1
  void setPickedView(int view);
  // The current frame's estimate under the selection options; nothing before its analysis or for options
  // the model cannot follow (select() says why: the selection panel shows it).
  std::optional<Estimate> currentEstimate() const;
  // The active network's softmax over all 25 views (the student's when it selects, the teacher's otherwise).
  static std::vector<double> confidences(const FrameAnalysis& analysis, const SelectionOptions& options);

  // --- annotations and comparisons
  AnnotationDocument* annotations() const { return annotations_; }
  const std::vector<MethodEvaluation>& comparisons() const { return comparisons_; }
  void addComparison(MethodEvaluation comparison);

 signals:
  void recordingOpened();  // a new recording (its first frame follows as frameChanged)
  void frameChanged(int index);
  void analysisReady(int index);
  void analysisFailed(int index, const QString& message);
  void analysingChanged(bool busy);
  void selectionChanged();  // options, compare mode or picked view
  void modelChanged();
  void sweepChanged();  // progress, finished or cleared
  void comparisonsChanged();
  void secondRunChanged();  // loaded, closed, or its comparison redone for new options
  // Something the user should know that did not stop the action (a damaged annotation sidecar, ...).
  void problem(const QString& message);

 private:
  void setBundle(std::shared_ptr<ModelBundle> bundle);
  void restartAnalyses();
  void loadCache();
  struct Run {
    std::shared_ptr<const AnalysisFileReader> file;  // an .h5, read when frames are asked for
    std::vector<AnalysedFrame> frames;               // JSON, read whole
    QString source;
  };
  Run readRun(const QString& path) const;
  void refreshSecondRunComparison();
  void scheduleCacheWrite();
  void writeCacheInBackground();
  // Starts selecting every frame anew in the background where the selection options changed and the
  // store is too large to do it at once.
  void reselectIfSlow();

  std::shared_ptr<const RecordingSource> recording_;
  std::optional<DepthFrame> frame_;
  int frameIndex_ = 0;
  QString path_;
  std::shared_ptr<ModelBundle> bundle_;
  std::shared_ptr<const Pipeline> pipeline_;
  std::unique_ptr<AnalysisStore> store_;  // before the queue and the sweep, which fill it
  long storeRevisionSeen_ = -1;
  QString recordingKey_, modelKey_, cachePath_, analysisSource_, secondRunSource_;
  std::unique_ptr<AnalysisStore> secondRun_;
  int secondRunComparison_ = -1;  // its entry in comparisons_
  long cacheRevisionWritten_ = -1;
  FrameAnalysisQueue* queue_;
  RecordingSweep* sweep_;
  AnnotationDocument* annotations_;
  QTimer* cacheTimer_;
  BackgroundTask* cacheTask_ = nullptr;
  BackgroundTask* reselectTask_ = nullptr;
  SelectionOptions options_;
  bool compare_ = false;
  int pickedView_ = -1;
  std::vector<MethodEvaluation> comparisons_;
};

}  // namespace hv::widgets
