// A dock's scrolled panel whose every line matters (the selection's fused error, teacher against
// student): its scroll area asks the dock for the height the panel takes at the width it has, so the
// other docks give up room instead and it never needs scrolling.
#pragma once

#include <QObject>

class QScrollArea;

namespace hv::studio {

class WholePanelBehavior : public QObject {
  Q_OBJECT

 public:
  explicit WholePanelBehavior(QScrollArea* scroll);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fit();
  QScrollArea* scroll_;
};

}  // namespace hv::studio
