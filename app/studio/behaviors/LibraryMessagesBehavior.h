// What hv_core and hv_io report through hv::Log (an fp16 batch rerun in fp32, a CUDA graph that could not
// be captured, ...) reaches the studio's user: in the status bar, and on stderr in batch mode, for as long
// as the window lives.
#pragma once

#include "hv/core/Log.h"

#include <QObject>

namespace hv::studio {

class StatusReporter;

class LibraryMessagesBehavior : public QObject {
  Q_OBJECT

 public:
  explicit LibraryMessagesBehavior(StatusReporter* reporter);
  ~LibraryMessagesBehavior() override;  // gives the process its previous sink back

 private:
  Log::Sink previous_;
};

}  // namespace hv::studio
