// The timeline's frame filter.
#include "hv/widgets/FrameFilterBox.h"

#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/AnnotationPanel.h"

#include <algorithm>

namespace hv::widgets {

FrameFilterBox::FrameFilterBox(AnnotationDocument* annotations, QWidget* parent)
    : QComboBox(parent), annotations_(annotations) {
  setObjectName("frameFilter");
  setToolTip(tr("Which frames the magenta ticks mark and Next Match visits"));
  rebuild();
  connect(annotations_, &AnnotationDocument::tagListChanged, this, &FrameFilterBox::rebuild);
  connect(this, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { emit filterChanged(filter()); });
}

QString FrameFilterBox::filter() const { return currentData().toString(); }

void FrameFilterBox::rebuild() {
  const QString current = filter();
  {
    const QSignalBlocker quiet(this);
    clear();
    addItem(tr("All frames"), "all");
    addItem(tr("Annotated"), "annotated");
    addItem(tr("Flagged"), "flagged");
    addItem(tr("Corrected"), "corrected");
    for (const std::string& t : annotations_->set().tagList) {
      addItem(tr("Tag: %1").arg(AnnotationPanel::tagDisplayName(t)), "tag:" + QString::fromStdString(t));
    }
    setCurrentIndex(std::max(0, findData(current)));
  }
  emit filterChanged(filter());
}

}  // namespace hv::widgets
