// The studio's analysis cache: every frame analysed for a recording, kept in an HDF5 analysis file
// beside it (under the studio's data folder when that folder is read-only), one per model and analysis
// options, so that a restart finds every analysed frame again. A cache is used only when its recording,
// model and options keys match; one that does not, or is damaged, is left unused and written anew.
#pragma once

#include "hv/core/ModelBundle.h"
#include "hv/io/AnalysedFrame.h"
#include "hv/io/RecordingAnalyzer.h"
#include "hv/io/RecordingSource.h"
#include "hv/widgets/AnalysisStore.h"

#include <QString>
#include <memory>
#include <vector>

namespace hv::widgets {

class AnalysisCache {
 public:
  // What identifies the analyses: the recording's name, length, camera and a hash of some of its frames;
  // the model's files (empty for weights only in memory: those are never cached); the analyzer's options.
  static QString recordingKey(const RecordingSource& recording);
  static QString modelKey(const ModelBundle& bundle);
  static QString optionsKey(const RecordingAnalyzerOptions& options);
  // The cache file for this recording path and model key (empty model key: none): beside a recording
  // on disk in a folder it may write to, else in the studio's data folder (a read-only dataset, or a
  // recording made on demand such as synth:SEED:FRAMES), apart by the recording's full path.
  static QString pathFor(const QString& recordingPath, const QString& modelKey);

  struct Loaded {
    std::shared_ptr<const AnalysisFileReader> file;  // its frames are read when asked for (AnalysisStore::attach)
    QString problem;  // why an existing cache was not used (damaged, another recording), for the user
  };
  // The cache at `path` when its keys match; none (and no problem) when there is no file.
  static Loaded load(const QString& path, const QString& recordingKey, const QString& modelKey,
                     const QString& optionsKey, int recordingFrames);
  // Writes the kept frames of `frames` atomically to `path`; hv::Error naming it on failure. Stops
  // without writing anything when `progress` is cancelled.
  static void write(const QString& path, const AnalysisStore::Snapshot& frames, const FrameResults& header,
                    int recordingFrames, int joints, const QString& recordingKey, const QString& modelKey,
                    TaskProgress* progress = nullptr);
};

}  // namespace hv::widgets
