// The open recording's annotations: every edit an undoable command, a sidecar saved atomically, autosaved
// a moment after each edit, offered back after a crash, and never overwritten unseen when it changed on disk.
#pragma once

#include "hv/io/AnnotationSet.h"

#include <QObject>
#include <QString>

class QTimer;
class QUndoStack;

namespace hv::widgets {

class AnnotationDocument : public QObject {
  Q_OBJECT

 public:
  explicit AnnotationDocument(QObject* parent = nullptr);

  // Starts on `recordingPath`'s sidecar (read when it exists; hv::Error naming it when it is broken, and
  // the annotations then start empty but that file is never overwritten without asking). The undo history
  // starts afresh.
  void open(const QString& recordingPath, int frameCount, const std::string& jointLayout);
  bool isOpen() const { return !path_.isEmpty(); }
  QString path() const { return path_; }
  QString autosavePath() const { return path_ + ".autosave"; }
  // Why the sidecar is not beside the recording (that folder is read-only), or empty.
  QString relocation() const { return relocation_; }
  const AnnotationSet& set() const { return set_; }
  const FrameAnnotation& frame(int index) const { return set_.frame(index); }
  QUndoStack* undoStack() const { return undo_; }
  bool isModified() const;

  // One undoable edit of a frame. Edits with the same `mergeKey` (not empty) following each other become
  // one undo step: a drag, or typing a note.
  void change(int frame, const FrameAnnotation& after, const QString& text, const QString& mergeKey = {});
  void setTagList(const std::vector<std::string>& tags);

  // An autosave newer than the saved sidecar (or any, when the sidecar could not be read), left by a
  // session that did not end cleanly.
  bool recoveryAvailable() const;
  // Takes the autosave's state as one undoable step (unsaved until saved).
  void recover();
  void discardRecovery();

  enum class SaveResult { Saved, ChangedOnDisk };
  // Writes the sidecar; ChangedOnDisk (nothing written) when someone else changed it since it was read,
  // or it could not be read, unless `overwrite`. hv::Error naming the file when writing fails (the
  // previous file stays whole).
  SaveResult save(bool overwrite = false);
  // Drops unsaved edits and reads the sidecar as it is on disk now.
  void reload();

 signals:
  void frameChanged(int frame);  // -1: any frame may have changed
  void tagListChanged();
  void modifiedChanged(bool modified);

 private:
  friend class AnnotationEditCommand;
  void apply(int frame, const FrameAnnotation& annotation);
  void applyTags(const std::vector<std::string>& tags);
  void applyAll(const AnnotationSet& set);
  void autosave();
  AnnotationSet fresh() const;

  AnnotationSet set_;
  QString path_, recordingPath_, relocation_, fingerprint_;
  bool unreadable_ = false;  // the sidecar on disk could not be read when opened
  int frameCount_ = 0;
  std::string layout_;
  QUndoStack* undo_;
  QTimer* autosaveTimer_;
};

}  // namespace hv::widgets
