// Timeline › Next Match (Ctrl+J): the next frame that the frame filter marks.
#pragma once

#include <QObject>

class QAction;

namespace hv::widgets {
class FrameFilterBox;
class StudioDocument;
class TimelineWidget;
}  // namespace hv::widgets

namespace hv::studio {

class StatusReporter;

class NextMatchReaction : public QObject {
  Q_OBJECT

 public:
  NextMatchReaction(QAction* action, widgets::StudioDocument* document, widgets::TimelineWidget* timeline,
                    widgets::FrameFilterBox* filter, StatusReporter* reporter);
};

}  // namespace hv::studio
