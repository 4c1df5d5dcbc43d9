// Status, errors and questions for the studio's user.
#include "StatusReporter.h"

#include <QMessageBox>
#include <QWidget>
#include <cstdio>

namespace hv::studio {

StatusReporter::StatusReporter(QWidget* window) : QObject(window), window_(window) {}

void StatusReporter::status(const QString& message) { emit statusChanged(message); }

void StatusReporter::error(const QString& message) {
  emit statusChanged(message);
  if (batch_)
    std::fprintf(stderr, "handview-studio: %s\n", message.toLocal8Bit().constData());
  else
    QMessageBox::warning(window_, tr("HandView Studio"), message);
}

bool StatusReporter::ask(const QString& question, bool batchAnswer) {
  if (batch_) return batchAnswer;
  return QMessageBox::question(window_, tr("HandView Studio"), question) == QMessageBox::Yes;
}

}  // namespace hv::studio
