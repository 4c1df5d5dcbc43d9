// Temporary-file-and-rename saving shared by every writer.
#include "hv/AtomicFile.h"

#include "hv/Error.h"
#include "hv/FileSystem.h"

#include <cstdio>
#include <fstream>

namespace hv {

std::string AtomicFile::temporaryPath(const std::string& path, const std::string& suffix) { return path + suffix; }

void AtomicFile::commit(const std::string& temporary, const std::string& path) {
  try {
    FileSystem::rename(temporary, path);
  } catch (const Error&) {
    std::remove(temporary.c_str());
    throw;
  }
}

void AtomicFile::writeText(const std::string& path, const std::string& text) {
  const std::string temporary = temporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) abandon(temporary, path, "cannot write");
    out << text;
    if (!out.flush()) abandon(temporary, path, "writing failed (disk full?)");
  }
  commit(temporary, path);
}

void AtomicFile::abandon(const std::string& temporary, const std::string& path, const std::string& problem) {
  std::remove(temporary.c_str());
  throw Error(path + ": " + problem);
}

}  // namespace hv
