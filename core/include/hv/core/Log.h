// Where hv_core and hv_io report what a user should hear of but no caller needs to act on.
#pragma once

#include <functional>
#include <string>

namespace hv {

enum class LogLevel { Info, Warning };

// The libraries never write to stderr themselves: a command line prints these messages, a GUI shows them,
// and a test or an embedding program that installs nothing hears nothing. Thread-safe: messages may come
// from worker threads, so a sink must be safe to call from any thread; calls to it are serialised.
class Log {
 public:
  using Sink = std::function<void(LogLevel level, const std::string& message)>;

  // Installs the process-wide sink (an empty one drops every message, the default) and returns the one it
  // replaces, so that a scope can restore it.
  static Sink setSink(Sink sink);

  // A message without a program name or a trailing newline: the sink adds what its medium needs.
  static void write(LogLevel level, const std::string& message);
  static void info(const std::string& message) { write(LogLevel::Info, message); }
  static void warning(const std::string& message) { write(LogLevel::Warning, message); }
};

std::string logLevelName(LogLevel level);  // "info", "warning"

}  // namespace hv
