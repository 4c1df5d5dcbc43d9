// Temporary-file-and-rename saving shared by every writer.
#include "hv/core/AtomicFile.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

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
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) abandon(temporary, path, std::string("cannot write: ") + std::strerror(errno));
  const char* data = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      abandon(temporary, path, "writing failed (" + why + ")");
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  // On disk before the rename: otherwise a power cut can leave the new name pointing at no data.
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    abandon(temporary, path, std::string("writing failed (") + std::strerror(errno) + ")");
  commit(temporary, path);
}

void AtomicFile::abandon(const std::string& temporary, const std::string& path, const std::string& problem) {
  std::remove(temporary.c_str());
  throw Error(path + ": " + problem);
}

}  // namespace hv
