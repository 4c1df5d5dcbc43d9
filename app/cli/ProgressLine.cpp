#include "ProgressLine.h"

#include <unistd.h>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace {
std::string duration(double s) {
  std::ostringstream out;
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    out << t / 3600 << "h" << (t % 3600) / 60 << "m";
  else if (t >= 60)
    out << t / 60 << "m" << t % 60 << "s";
  else
    out << t << "s";
  return out.str();
}
}  // namespace

ProgressLine::ProgressLine(std::string label, long total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      lastPrint_(start_ - std::chrono::hours(1)) {}

void ProgressLine::update(long done, const std::string& detail) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double sinceLast = std::chrono::duration<double>(now - lastPrint_).count();
  if (done < total_ && sinceLast < (terminal_ ? 0.2 : 10.0)) return;
  lastPrint_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::ostringstream line;
  line << label_ << ": " << done << "/" << total_;
  if (total_ > 0) line << " (" << (100 * done / total_) << "%)";
  if (done > 0 && done < total_) line << ", ETA " << duration(elapsed / done * (total_ - done));
  if (!detail.empty()) line << ", " << detail;
  if (terminal_) {
    std::cerr << "\r\033[K" << line.str() << std::flush;
    open_ = true;
  } else {
    std::cerr << line.str() << "\n";
  }
}

void ProgressLine::note(const std::string& text) {
  if (quiet_) return;
  if (open_) std::cerr << "\r\033[K";
  std::cerr << label_ << ": " << text << "\n";
  open_ = false;
  lastPrint_ = std::chrono::steady_clock::now() - std::chrono::hours(1);
}

void ProgressLine::finish(const std::string& summary) {
  if (quiet_) return;
  if (open_) std::cerr << "\r\033[K";
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::cerr << label_ << ": " << summary << " in " << duration(elapsed) << "\n";
  open_ = false;
}

std::string ProgressLine::fixed(double value, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}
