// A dock's scrolled panel whose every line matters (the selection's fused error, teacher against
// student): its scroll area asks the dock for the height the panel takes at the width it has, so the
// other docks give up room instead and it never needs scrolling, and for the width its controls take, so
// that it is never cut at the side (presenter mode's larger type); nor does it keep room it does not need
// (a larger window, fewer lines): that goes to the dock below it, where a panel may be scrolling (the
// annotation tools at 1920x1200). Given a height function, the dock is
// asked for the height of the part of the panel that it measures (the rest may scroll), as far as the
// other docks of its column can give it up.
#pragma once

#include <QObject>
#include <QPointer>
#include <QWidget>

#include <functional>

class QScrollArea;

namespace hv::studio {

class WholePanelBehavior : public QObject {
  Q_OBJECT

 public:
  explicit WholePanelBehavior(QScrollArea* scroll, std::function<int(int width)> height = {});

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fit();
  void fitPart(int width);
  void giveUpSpareRoom(int panelHeight);
  QScrollArea* scroll_;
  QPointer<QWidget> viewport_, panel_;
  std::function<int(int)> height_;
  bool resizing_ = false;
  bool spareQueued_ = false;
};

}  // namespace hv::studio
