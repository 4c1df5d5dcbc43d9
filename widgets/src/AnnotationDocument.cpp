// Sidecar location, autosave, recovery and conflict detection around an hv::AnnotationSet.
#include "hv/widgets/AnnotationDocument.h"

#include "hv/core/Error.h"
#include "hv/widgets/AnnotationEditCommand.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

namespace hv::widgets {

namespace {
// A sidecar for a recording whose folder cannot be written: under the studio's data folder, named after
// the recording and a hash of its full path (two recordings called "test" stay apart).
QString relocatedPath(const QString& recordingPath) {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/annotations";
  QDir().mkpath(dir);
  const QString absolute = QFileInfo(recordingPath).absoluteFilePath();
  const QByteArray hash = QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(10);
  return dir + "/" + QFileInfo(absolute).fileName() + "-" + hash + ".annotations.json";
}
}  // namespace

AnnotationDocument::AnnotationDocument(QObject* parent)
    : QObject(parent), undo_(new QUndoStack(this)), autosaveTimer_(new QTimer(this)) {
  autosaveTimer_->setSingleShot(true);
  autosaveTimer_->setInterval(1500);
  connect(autosaveTimer_, &QTimer::timeout, this, &AnnotationDocument::autosave);
  connect(undo_, &QUndoStack::indexChanged, this, [this] { autosaveTimer_->start(); });
  connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

AnnotationSet AnnotationDocument::fresh() const {
  AnnotationSet set;
  set.recording = recordingPath_.toStdString();
  set.frameCount = frameCount_;
  set.jointLayout = layout_;
  return set;
}

void AnnotationDocument::open(const QString& recordingPath, int frameCount, const std::string& jointLayout) {
  // Clearing a history that had steps restarts the autosave timer (indexChanged): stopped after it, or a
  // moment later the new recording's autosave, the crashed session's work it offers back, is deleted.
  undo_->clear();
  autosaveTimer_->stop();
  recordingPath_ = recordingPath;
  frameCount_ = frameCount;
  layout_ = jointLayout;
  path_ = QString::fromStdString(AnnotationSet::sidecarPath(recordingPath.toStdString()));
  relocation_.clear();
  const QFileInfo beside(path_);
  if (!QFile::exists(path_) && !QFileInfo(beside.absolutePath()).isWritable()) {
    relocation_ =
        tr("%1 is read-only: annotations are kept in %2").arg(beside.absolutePath(), relocatedPath(recordingPath));
    path_ = relocatedPath(recordingPath);
  }
  set_ = fresh();
  fingerprint_ = QString::fromStdString(AnnotationSet::fingerprint(path_.toStdString()));
  unreadable_ = false;
  emit frameChanged(-1);
  emit tagListChanged();
  if (!fingerprint_.isEmpty()) {
    // A sidecar that cannot be read is still the annotator's work: save() will not write over it unasked,
    // and it does not hide the autosave, which may be the only good copy now.
    unreadable_ = true;
    AnnotationSet read = AnnotationSet::read(path_.toStdString());  // throws naming the file; set_ stays fresh
    if (read.frameCount != frameCount) {
      throw Error(path_.toStdString() + ": annotates " + std::to_string(read.frameCount) +
                  " frames, the recording has " + std::to_string(frameCount));
    }
    unreadable_ = false;
    if (read.jointLayout.empty()) read.jointLayout = jointLayout;
    set_ = std::move(read);
    emit frameChanged(-1);
    emit tagListChanged();
  }
}

bool AnnotationDocument::isModified() const { return !undo_->isClean(); }

void AnnotationDocument::change(int frame, const FrameAnnotation& after, const QString& text, const QString& mergeKey) {
  if (!isOpen() || after == set_.frame(frame)) return;
  const FrameAnnotation before = set_.frame(frame);
  set_.setFrame(frame, after);  // validates before anything enters the history (throws hv::Error)
  undo_->push(AnnotationEditCommand::frameEdit(this, frame, before, after, text, mergeKey));
}

void AnnotationDocument::setTagList(const std::vector<std::string>& tags) {
  if (!isOpen() || tags == set_.tagList) return;
  undo_->push(AnnotationEditCommand::tagListEdit(this, set_.tagList, tags));
}

void AnnotationDocument::apply(int frame, const FrameAnnotation& annotation) {
  set_.setFrame(frame, annotation);
  emit frameChanged(frame);
}

void AnnotationDocument::applyTags(const std::vector<std::string>& tags) {
  set_.tagList = tags;
  emit tagListChanged();
}

void AnnotationDocument::applyAll(const AnnotationSet& set) {
  set_ = set;
  emit frameChanged(-1);
  emit tagListChanged();
}

void AnnotationDocument::autosave() {
  if (!isOpen()) return;
  try {
    if (isModified())
      set_.write(autosavePath().toStdString());
    else
      QFile::remove(autosavePath());
  } catch (const Error&) {
    // An autosave that cannot be written must not interrupt the annotator; saving reports the problem.
  }
}

bool AnnotationDocument::recoveryAvailable() const {
  if (!isOpen() || !QFile::exists(autosavePath())) return false;
  const QFileInfo autosaved(autosavePath()), saved(path_);
  if (!unreadable_ && saved.exists() && saved.lastModified() > autosaved.lastModified()) return false;
  try {
    return AnnotationSet::read(autosavePath().toStdString()).toJson() != set_.toJson();
  } catch (const Error&) {
    return false;  // a broken autosave is worth nothing
  }
}

void AnnotationDocument::recover() {
  AnnotationSet recovered = AnnotationSet::read(autosavePath().toStdString());
  if (recovered.frameCount != frameCount_) {
    throw Error(autosavePath().toStdString() + ": annotates another number of frames than the recording has");
  }
  undo_->push(AnnotationEditCommand::wholeSet(this, set_, recovered, tr("Recover Unsaved Annotations")));
}

void AnnotationDocument::discardRecovery() { QFile::remove(autosavePath()); }

AnnotationDocument::SaveResult AnnotationDocument::save(bool overwrite) {
  if (!isOpen()) throw Error("no recording is open");
  const QString onDisk = QString::fromStdString(AnnotationSet::fingerprint(path_.toStdString()));
  if (!overwrite && (unreadable_ || onDisk != fingerprint_)) return SaveResult::ChangedOnDisk;
  set_.write(path_.toStdString());
  unreadable_ = false;
  fingerprint_ = QString::fromStdString(AnnotationSet::fingerprint(path_.toStdString()));
  undo_->setClean();
  autosaveTimer_->stop();
  QFile::remove(autosavePath());
  return SaveResult::Saved;
}

void AnnotationDocument::reload() { open(recordingPath_, frameCount_, layout_); }

}  // namespace hv::widgets
