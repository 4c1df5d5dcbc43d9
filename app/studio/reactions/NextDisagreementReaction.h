// View › Next Biggest Disagreement: the frames where the two runs' fused poses are farthest apart, from the
// largest down (the timeline's difference strip).
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class StudioDocument;
class TimelineWidget;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class NextDisagreementReaction : public QObject {
  Q_OBJECT

 public:
  NextDisagreementReaction(QAction* action, widgets::StudioDocument* document, widgets::TimelineWidget* timeline,
                           StatusReporter* reporter);
};

}  // namespace hv::studio
