// The libraries' messages in the studio.
#include "behaviors/LibraryMessagesBehavior.h"

#include "StatusReporter.h"

#include <QMetaObject>
#include <QPointer>
#include <cstdio>

namespace hv::studio {

LibraryMessagesBehavior::LibraryMessagesBehavior(StatusReporter* reporter) : QObject(reporter) {
  // Messages come from worker threads too: they are queued to the GUI thread, and dropped once the
  // window is gone.
  QPointer<StatusReporter> target(reporter);
  previous_ = Log::setSink([target](LogLevel level, const std::string& text) {
    const QString message = QString::fromStdString(text);
    QMetaObject::invokeMethod(
        target.data(),
        [target, level, message] {
          if (!target) return;
          if (target->batchMode()) {
            std::fprintf(stderr, "handview-studio: %s: %s\n", logLevelName(level).c_str(),
                         message.toLocal8Bit().constData());
          }
          target->status(message);
        },
        Qt::QueuedConnection);
  });
}

LibraryMessagesBehavior::~LibraryMessagesBehavior() { Log::setSink(previous_); }

}  // namespace hv::studio
