// Commands carry both states, so undo and redo are plain assignments.
#include "hv/widgets/AnnotationEditCommand.h"

#include "hv/widgets/AnnotationDocument.h"

namespace hv::widgets {

AnnotationEditCommand* AnnotationEditCommand::frameEdit(AnnotationDocument* document, int frame,
                                                        const FrameAnnotation& before, const FrameAnnotation& after,
                                                        const QString& text, const QString& mergeKey) {
  auto* c = new AnnotationEditCommand(document, text);
  c->frame_ = frame;
  c->before_ = before;
  c->after_ = after;
  c->mergeKey_ = mergeKey;
  return c;
}

AnnotationEditCommand* AnnotationEditCommand::tagListEdit(AnnotationDocument* document,
                                                          const std::vector<std::string>& before,
                                                          const std::vector<std::string>& after) {
  auto* c = new AnnotationEditCommand(document, QObject::tr("Edit Tag List"));
  c->tagsBefore_ = before;
  c->tagsAfter_ = after;
  return c;
}

AnnotationEditCommand* AnnotationEditCommand::wholeSet(AnnotationDocument* document, const AnnotationSet& before,
                                                       const AnnotationSet& after, const QString& text) {
  auto* c = new AnnotationEditCommand(document, text);
  c->setBefore_ = before;
  c->setAfter_ = after;
  return c;
}

void AnnotationEditCommand::undo() {
  if (setBefore_)
    document_->applyAll(*setBefore_);
  else if (tagsBefore_)
    document_->applyTags(*tagsBefore_);
  else
    document_->apply(frame_, before_);
}

void AnnotationEditCommand::redo() {
  if (setAfter_)
    document_->applyAll(*setAfter_);
  else if (tagsAfter_)
    document_->applyTags(*tagsAfter_);
  else
    document_->apply(frame_, after_);
}

bool AnnotationEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const AnnotationEditCommand*>(other);
  if (o->mergeKey_ != mergeKey_ || o->frame_ != frame_) return false;
  after_ = o->after_;  // the drag's or the typing's latest state; `before_` stays where it began
  return true;
}

}  // namespace hv::widgets
