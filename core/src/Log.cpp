// The process-wide log sink.
#include "hv/core/Log.h"

#include <mutex>
#include <utility>

namespace hv {
namespace {

std::mutex& sinkMutex() {
  static std::mutex mutex;
  return mutex;
}

Log::Sink& currentSink() {
  static Log::Sink sink;
  return sink;
}

}  // namespace

Log::Sink Log::setSink(Sink sink) {
  std::lock_guard<std::mutex> lock(sinkMutex());
  return std::exchange(currentSink(), std::move(sink));
}

// The sink runs under the lock: lines from two threads never interleave, and setSink cannot destroy a sink
// that is still running. A sink must therefore not log itself.
void Log::write(LogLevel level, const std::string& message) {
  std::lock_guard<std::mutex> lock(sinkMutex());
  if (currentSink()) currentSink()(level, message);
}

std::string logLevelName(LogLevel level) { return level == LogLevel::Warning ? "warning" : "info"; }

}  // namespace hv
