// Help › Keyboard Shortcuts: a table made from the window's actions and buttons as they are, so that it
// never lists a key the studio does not answer or misses one it does.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <vector>

class QAction;
class QDialog;
class QWidget;

namespace hv::studio {

class ShortcutsReaction : public QObject {
  Q_OBJECT

 public:
  struct Entry {
    QString where;  // the menu or dock it is in
    QString what;   // the action's text, without its mnemonic
    QString keys;   // every shortcut, in the platform's notation
  };
  ShortcutsReaction(QAction* action, QWidget* window);
  // Every action and button of `window` that has a shortcut, in menu order.
  static std::vector<Entry> entries(QWidget* window);
  QDialog* dialog() const { return dialog_; }

 private:
  void show();
  QWidget* window_;
  QDialog* dialog_ = nullptr;
};

}  // namespace hv::studio
