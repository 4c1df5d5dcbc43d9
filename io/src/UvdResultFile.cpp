// UVD text reading with line-exact error messages, and writing.
#include "hv/io/UvdResultFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace hv {

std::vector<Eigen::MatrixX3d> UvdResultFile::read(const std::string& path, int joints, bool skipLeadingName) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  std::vector<Eigen::MatrixX3d> frames;
  std::string line;
  int lineNumber = 0;
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::string where = path + ":" + std::to_string(lineNumber);
    values.clear();
    const char* p = line.c_str();
    bool first = true;
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (!*p) break;
      const char* start = p;
      while (*p && *p != ' ' && *p != '\t' && *p != '\r') ++p;
      const std::string token(start, p);
      if (first && skipLeadingName) {
        first = false;
        continue;
      }
      first = false;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || errno == ERANGE)
        throw Error(where + ": '" + token + "' is not a number");
      if (!std::isfinite(v)) throw Error(where + ": holds " + token + " (NaN or infinite)");
      values.push_back(v);
    }
    if (values.empty()) {
      if (in.peek() == EOF) break;  // a final empty line
      throw Error(where + ": empty line");
    }
    if (joints <= 0) {
      if (values.size() % 3 != 0)
        throw Error(where + ": " + std::to_string(values.size()) + " values, not a multiple of 3");
      joints = static_cast<int>(values.size() / 3);
    }
    if (values.size() != static_cast<size_t>(3 * joints)) {
      throw Error(where + ": " + std::to_string(values.size()) + " values, expected " + std::to_string(3 * joints) +
                  " (" + std::to_string(joints) + " joints x u v d)");
    }
    Eigen::MatrixX3d frame(joints, 3);
    for (int j = 0; j < joints; ++j) frame.row(j) << values[3 * j], values[3 * j + 1], values[3 * j + 2];
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) throw Error(path + ": holds no frames");
  return frames;
}

void UvdResultFile::write(const std::string& path, const std::vector<Eigen::MatrixX3d>& uvd) {
  const std::string temporary = AtomicFile::temporaryPath(path);
  {
    FILE* out = std::fopen(temporary.c_str(), "w");
    if (!out) throw Error(path + ": cannot write");
    for (const Eigen::MatrixX3d& frame : uvd) {
      for (Eigen::Index j = 0; j < frame.rows(); ++j) {
        std::fprintf(out, "%s%.3f %.3f %.3f", j ? " " : "", frame(j, 0), frame(j, 1), frame(j, 2));
      }
      std::fputc('\n', out);
    }
    if (std::fclose(out) != 0) AtomicFile::abandon(temporary, path, "writing failed (disk full?)");
  }
  AtomicFile::commit(temporary, path);
}

}  // namespace hv
