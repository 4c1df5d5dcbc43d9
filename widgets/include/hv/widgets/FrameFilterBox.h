// Which frames the timeline marks and Next Match visits: all, annotated, flagged, corrected, or those with
// one of the annotations' tags (the list follows the tag vocabulary). The data of each item is its
// FrameAnnotation::matches() filter.
#pragma once

#include <QComboBox>

namespace hv::widgets {

class AnnotationDocument;

class FrameFilterBox : public QComboBox {
  Q_OBJECT

 public:
  explicit FrameFilterBox(AnnotationDocument* annotations, QWidget* parent = nullptr);
  QString filter() const;

 signals:
  void filterChanged(const QString& filter);

 private:
  void rebuild();
  AnnotationDocument* annotations_;
};

}  // namespace hv::widgets
