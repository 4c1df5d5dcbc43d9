// Help › User Guide (F1): docs/user-guide.md with its pictures, rendered. The guide is built into the
// program (its resources), so that it opens from the build tree and from an install alike.
#pragma once

#include <QObject>
#include <QUrl>

class QAction;
class QDialog;
class QTextBrowser;
class QWidget;

namespace hv::studio {

class UserGuideReaction : public QObject {
  Q_OBJECT

 public:
  UserGuideReaction(QAction* action, QWidget* window);
  static QUrl guideUrl();
  QTextBrowser* browser() const { return browser_; }

 private:
  void show();
  QWidget* window_;
  QDialog* dialog_ = nullptr;
  QTextBrowser* browser_ = nullptr;
};

}  // namespace hv::studio
