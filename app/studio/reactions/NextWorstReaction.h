// Timeline › Next Worst (Ctrl+W): the frame with the largest error, then the next largest, and so on.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class StudioDocument;
class TimelineWidget;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class NextWorstReaction : public QObject {
  Q_OBJECT

 public:
  NextWorstReaction(QAction* action, widgets::StudioDocument* document, widgets::TimelineWidget* timeline,
                    StatusReporter* reporter);
};

}  // namespace hv::studio
