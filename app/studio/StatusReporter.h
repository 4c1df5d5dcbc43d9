// Where the studio tells its user what happened: the status bar for news, a dialog for errors (stderr
// instead in batch mode, where nobody could answer a dialog).
#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace hv::studio {

class StatusReporter : public QObject {
  Q_OBJECT

 public:
  explicit StatusReporter(QWidget* window);

  // Batch mode (--screenshot, tests): no dialogs; errors and questions' defaults go to stderr.
  void setBatchMode(bool batch) { batch_ = batch; }
  bool batchMode() const { return batch_; }
  QWidget* window() const { return window_; }

  void status(const QString& message);
  void error(const QString& message);
  // A yes/no question; batch mode answers `batchAnswer` without asking.
  bool ask(const QString& question, bool batchAnswer);

 signals:
  void statusChanged(const QString& message);

 private:
  QWidget* window_;
  bool batch_ = false;
};

}  // namespace hv::studio
