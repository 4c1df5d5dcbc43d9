// Progress with an ETA on stderr: one line rewritten in place on a terminal, plain lines (every few
// seconds) when stderr is a file or a pipe, nothing with --quiet.
#pragma once

#include <chrono>
#include <string>

class ProgressLine {
 public:
  ProgressLine(std::string label, long total, bool quiet);
  // `done` of `total` finished; `detail` is appended (losses, errors). Lines are rate-limited.
  void update(long done, const std::string& detail = {});
  // A line that must be kept (an evaluation result): printed on its own line.
  void note(const std::string& text);
  void finish(const std::string& summary);
  // A number with `digits` decimals, for the details of progress and summary lines.
  static std::string fixed(double value, int digits);

 private:
  std::string label_;
  long total_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  bool open_ = false;  // a rewritable line is on screen
};
