// One undoable annotation edit: a frame's annotation, the tag vocabulary, or (recovery) the whole set.
#pragma once

#include "hv/io/AnnotationSet.h"

#include <QString>
#include <QUndoCommand>
#include <optional>

namespace hv::widgets {

class AnnotationDocument;

class AnnotationEditCommand : public QUndoCommand {
 public:
  static AnnotationEditCommand* frameEdit(AnnotationDocument* document, int frame, const FrameAnnotation& before,
                                          const FrameAnnotation& after, const QString& text, const QString& mergeKey);
  static AnnotationEditCommand* tagListEdit(AnnotationDocument* document, const std::vector<std::string>& before,
                                            const std::vector<std::string>& after);
  static AnnotationEditCommand* wholeSet(AnnotationDocument* document, const AnnotationSet& before,
                                         const AnnotationSet& after, const QString& text);

  void undo() override;
  void redo() override;
  int id() const override { return mergeKey_.isEmpty() ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationEditCommand(AnnotationDocument* document, const QString& text) : QUndoCommand(text), document_(document) {}
  AnnotationDocument* document_;
  int frame_ = -1;
  FrameAnnotation before_, after_;
  std::optional<std::vector<std::string>> tagsBefore_, tagsAfter_;
  std::optional<AnnotationSet> setBefore_, setAfter_;
  QString mergeKey_;
};

}  // namespace hv::widgets
