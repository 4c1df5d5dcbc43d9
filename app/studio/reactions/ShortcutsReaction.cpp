// The keyboard shortcuts dialog.
#include "reactions/ShortcutsReaction.h"

#include <QAbstractButton>
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hv::studio {

namespace {
QString plain(QString text) {
  text.remove(QRegularExpression("&(?!&)"));
  text.remove(QChar(0x2026));
  return text;
}

QString keysOf(const QList<QKeySequence>& shortcuts) {
  QStringList keys;
  for (const QKeySequence& k : shortcuts) {
    if (!k.isEmpty()) keys << k.toString(QKeySequence::NativeText);
  }
  return keys.join(QStringLiteral(", "));
}

void walk(QMenu* menu, const QString& where, std::vector<ShortcutsReaction::Entry>& out, QSet<QAction*>& seen) {
  for (QAction* action : menu->actions()) {
    if (action->menu()) {
      walk(action->menu(), where + QStringLiteral(" \u203a ") + plain(action->menu()->title()), out, seen);
      continue;
    }
    seen.insert(action);
    const QString keys = keysOf(action->shortcuts());
    if (!keys.isEmpty()) out.push_back({where, plain(action->text()), keys});
  }
}

// The dock a widget sits in, by its title; the window's own name otherwise.
QString placeOf(QWidget* widget) {
  for (QWidget* w = widget; w; w = w->parentWidget()) {
    if (auto* dock = qobject_cast<QDockWidget*>(w)) return dock->windowTitle();
  }
  return {};
}
}  // namespace

ShortcutsReaction::ShortcutsReaction(QAction* action, QWidget* window) : QObject(action), window_(window) {
  connect(action, &QAction::triggered, this, &ShortcutsReaction::show);
}

std::vector<ShortcutsReaction::Entry> ShortcutsReaction::entries(QWidget* window) {
  std::vector<Entry> out;
  QSet<QAction*> seen;
  if (auto* bar = window->findChild<QMenuBar*>()) {
    for (QAction* top : bar->actions()) {
      if (top->menu()) walk(top->menu(), plain(top->menu()->title()), out, seen);
    }
  }
  // The window's own actions (the timeline's buttons trigger them) and buttons with keys of their own.
  for (QAction* action : window->actions()) {
    if (seen.contains(action)) continue;
    const QString keys = keysOf(action->shortcuts());
    if (keys.isEmpty()) continue;
    QString where;
    for (QAbstractButton* b : window->findChildren<QAbstractButton*>()) {
      if (plain(b->text()) == plain(action->text())) where = placeOf(b);
    }
    out.push_back({where, plain(action->text()), keys});
  }
  for (QAbstractButton* button : window->findChildren<QAbstractButton*>()) {
    const QString keys = keysOf({button->shortcut()});
    if (!keys.isEmpty()) out.push_back({placeOf(button), plain(button->text()), keys});
  }
  return out;
}

void ShortcutsReaction::show() {
  delete dialog_;
  dialog_ = new QDialog(window_);
  dialog_->setObjectName("shortcutsDialog");
  dialog_->setWindowTitle(tr("Keyboard Shortcuts"));
  auto* layout = new QVBoxLayout(dialog_);
  const std::vector<Entry> list = entries(window_);
  auto* table = new QTableWidget(static_cast<int>(list.size()), 3, dialog_);
  table->setObjectName("shortcutsTable");
  table->setHorizontalHeaderLabels({tr("Keys"), tr("Action"), tr("Where")});
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  for (int row = 0; row < static_cast<int>(list.size()); ++row) {
    table->setItem(row, 0, new QTableWidgetItem(list[row].keys));
    table->setItem(row, 1, new QTableWidgetItem(list[row].what));
    table->setItem(row, 2, new QTableWidgetItem(list[row].where));
  }
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog_);
  connect(buttons, &QDialogButtonBox::rejected, dialog_, &QDialog::close);
  layout->addWidget(buttons);
  const int width = table->horizontalHeader()->length() + 60;
  dialog_->resize(std::max(width, 420), std::min(700, 80 + table->verticalHeader()->length() + 40));
  dialog_->show();
}

}  // namespace hv::studio
