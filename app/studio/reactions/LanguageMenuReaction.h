// View › Language: the system's language, English or a shipped translation, for the next start (Qt's
// widgets cannot be re-translated in place without rebuilding every string the window made).
#pragma once

#include <QObject>

class QMenu;

namespace hv::studio {

class StatusReporter;

class LanguageMenuReaction : public QObject {
  Q_OBJECT

 public:
  LanguageMenuReaction(QMenu* menu, StatusReporter* reporter);
};

}  // namespace hv::studio
