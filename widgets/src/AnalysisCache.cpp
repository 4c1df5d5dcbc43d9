// The analysis cache on disk.
#include "hv/widgets/AnalysisCache.h"

#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"
#include "hv/io/AnnotationSet.h"
#include "hv/widgets/BackgroundTask.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace hv::widgets {

QString AnalysisCache::recordingKey(const RecordingSource& recording) {
  QCryptographicHash hash(QCryptographicHash::Sha1);
  const CameraIntrinsics c = recording.intrinsics();
  hash.addData(QByteArray::fromStdString(
      recording.name() + "|" + std::to_string(recording.frameCount()) + "|" + std::to_string(c.fx) + "," +
      std::to_string(c.fy) + "," + std::to_string(c.u0) + "," + std::to_string(c.v0) + "," + std::to_string(c.width) +
      "x" + std::to_string(c.height) + "|" + recording.jointLayout()));
  // The first, middle and last frames' depth and ground truth: a recording rewritten under the same name
  // changes them.
  const int n = recording.frameCount();
  for (int i : {0, n / 2, n - 1}) {
    if (i < 0) continue;
    try {
      const DepthFrame f = recording.frame(i);
      hash.addData(QByteArrayView(reinterpret_cast<const char*>(f.depthMm.data()),
                                  static_cast<qsizetype>(f.depthMm.size() * sizeof(f.depthMm[0]))));
      if (f.groundTruthXyzMm)
        hash.addData(QByteArrayView(reinterpret_cast<const char*>(f.groundTruthXyzMm->data()),
                                    static_cast<qsizetype>(f.groundTruthXyzMm->size() * sizeof(double))));
    } catch (const Error& e) {
      hash.addData(QByteArray(e.what()));
    }
  }
  return QString::fromLatin1(hash.result().toHex());
}

QString AnalysisCache::modelKey(const ModelBundle& bundle) {
  if (bundle.directory().empty()) return {};  // weights only in memory
  QCryptographicHash hash(QCryptographicHash::Sha1);
  const QDir dir(QString::fromStdString(bundle.directory()));
  const QStringList files = dir.entryList({"model.json", "*.safetensors"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) return {};
  for (const QString& name : files) {
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::ReadOnly)) return {};
    hash.addData(name.toUtf8());
    hash.addData(&file);
  }
  return QString::fromLatin1(hash.result().toHex());
}

QString AnalysisCache::optionsKey(const RecordingAnalyzerOptions& options) {
  QString key = QString::fromStdString("locator=" + locatorModeName(options.locator));
  const CropOutlierFilterOptions& p = options.prefilter;
  key += QString(";prefilter=%1,%2,%3,%4,%5")
             .arg(static_cast<int>(p.method))
             .arg(p.meanNeighbours)
             .arg(p.stddevFactor)
             .arg(p.radiusMm)
             .arg(p.minNeighbours);
  return key;
}

QString AnalysisCache::pathFor(const QString& recordingPath, const QString& modelKey) {
  if (modelKey.isEmpty()) return {};
  QString base = QString::fromStdString(AnnotationSet::sidecarPath(recordingPath.toStdString()));
  base.chop(QString(".annotations.json").size());
  const QString name = QFileInfo(base).fileName() + ".analysis-" + modelKey.left(10) + ".h5";
  // A recording made on demand (synth:...) is no file: "beside it" would be the working folder.
  const bool onDisk = QFileInfo::exists(recordingPath);
  const QFileInfo folder(QFileInfo(base).absolutePath());
  if (onDisk && folder.isDir() && folder.isWritable()) return QFileInfo(base).absolutePath() + "/" + name;
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/analysis";
  QDir().mkpath(dir);
  const QString identity = onDisk ? QFileInfo(base).absoluteFilePath() : recordingPath;
  const QByteArray hash = QCryptographicHash::hash(identity.toUtf8(), QCryptographicHash::Sha1).toHex().left(10);
  return dir + "/" + QString::fromLatin1(hash) + "-" + name;
}

AnalysisCache::Loaded AnalysisCache::load(const QString& path, const QString& recordingKey, const QString& modelKey,
                                          const QString& optionsKey, int recordingFrames) {
  Loaded out;
  if (path.isEmpty() || !QFileInfo::exists(path)) return out;
  try {
    auto file = std::make_shared<const AnalysisFileReader>(path.toStdString());
    const AnalysisFileHeader& h = file->header();
    const QString fileOptions = h.options.contains("studio")
                                    ? QString::fromStdString(hv::readJson(
                                          "options", [&] { return hv::jsonField<std::string>(h.options, "studio"); }))
                                    : QString();
    if (QString::fromStdString(h.recordingKey) != recordingKey || h.recordingFrames != recordingFrames) {
      out.problem = QCoreApplication::translate("hv::widgets::AnalysisCache",
                                                "The analysis cache %1 is of another version of this recording: it is "
                                                "not used, and is written anew as frames are analysed.")
                        .arg(path);
      return out;
    }
    if (QString::fromStdString(h.modelKey) != modelKey || fileOptions != optionsKey) return out;  // another model's
    out.file = std::move(file);
  } catch (const Error& e) {
    out.file.reset();
    out.problem = QCoreApplication::translate("hv::widgets::AnalysisCache",
                                              "The analysis cache could not be read (%1): it is not used, and is "
                                              "written anew as frames are analysed. The annotations are not affected.")
                      .arg(QString::fromStdString(e.what()));
  }
  return out;
}

void AnalysisCache::write(const QString& path, const AnalysisStore::Snapshot& frames, const FrameResults& results,
                          int recordingFrames, int joints, const QString& recordingKey, const QString& modelKey,
                          TaskProgress* progress) {
  AnalysisFileHeader h;
  h.recording = results.recording;
  h.model = results.model;
  h.jointLayout = results.jointLayout;
  h.camera = results.camera;
  h.options = results.options;
  h.recordingFrames = recordingFrames;
  h.joints = joints;
  h.recordingKey = recordingKey.toStdString();
  h.modelKey = modelKey.toStdString();
  AnalysisFileWriter writer(path.toStdString(), h);
  if (progress) progress->setTotal(frames.frameCount());
  for (int i = 0; i < frames.frameCount(); ++i) {
    if (progress && progress->cancelled()) return;  // the writer removes what it began
    if (const auto f = frames.get(i)) writer.append(*f);
    if (progress) progress->advance();
  }
  writer.commit();
}

}  // namespace hv::widgets
