// Temporary-file-and-rename saving shared by every writer.
#include "hv/AtomicFile.h"

#include "hv/Error.h"

#include <cstdio>
#include <filesystem>

namespace hv {

std::string AtomicFile::temporaryPath(const std::string& path, const std::string& suffix) { return path + suffix; }

void AtomicFile::commit(const std::string& temporary, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) abandon(temporary, path, "cannot replace (" + ec.message() + ")");
}

void AtomicFile::abandon(const std::string& temporary, const std::string& path, const std::string& problem) {
  std::remove(temporary.c_str());
  throw Error(path + ": " + problem);
}

}  // namespace hv
