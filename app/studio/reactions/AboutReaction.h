// Help › About: versions of HandView, Qt, VTK and LibTorch.
#pragma once

#include <QObject>
#include <QString>

class QAction;
class QWidget;

namespace hv::studio {

class AboutReaction : public QObject {
  Q_OBJECT

 public:
  AboutReaction(QAction* action, QWidget* window);
  static QString versionsText();
};

}  // namespace hv::studio
