// POSIX implementations of the file-system helpers.
#include "hv/core/FileSystem.h"

#include "hv/core/Error.h"

#include <dirent.h>
#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hv {

namespace {
bool statOf(const std::string& path, struct stat& st) { return ::stat(path.c_str(), &st) == 0; }
}  // namespace

bool FileSystem::exists(const std::string& path) {
  struct stat st;
  return statOf(path, st);
}

bool FileSystem::isDirectory(const std::string& path) {
  struct stat st;
  return statOf(path, st) && S_ISDIR(st.st_mode);
}

bool FileSystem::isFile(const std::string& path) {
  struct stat st;
  return statOf(path, st) && S_ISREG(st.st_mode);
}

std::uint64_t FileSystem::fileSize(const std::string& path) {
  struct stat st;
  if (!statOf(path, st)) throw Error(path + ": " + std::strerror(errno));
  return static_cast<std::uint64_t>(st.st_size);
}

void FileSystem::makeDirectories(const std::string& path) {
  for (size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string prefix = path.substr(0, slash);
    if (!prefix.empty() && ::mkdir(prefix.c_str(), 0777) != 0 && errno != EEXIST) {
      throw Error(prefix + ": cannot create the folder (" + std::strerror(errno) + ")");
    }
    if (slash == std::string::npos) break;
  }
  if (!isDirectory(path)) throw Error(path + ": exists and is not a folder");
}

void FileSystem::rename(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) throw Error(to + ": cannot replace (" + std::strerror(errno) + ")");
}

void FileSystem::remove(const std::string& path) { ::unlink(path.c_str()); }

void FileSystem::removeAll(const std::string& path) {
  ::nftw(
      path.c_str(), [](const char* p, const struct stat*, int, struct FTW*) { return ::remove(p) == 0 ? 0 : 0; }, 16,
      FTW_DEPTH | FTW_PHYS);
}

std::string FileSystem::join(const std::string& folder, const std::string& name) {
  if (folder.empty()) return name;
  return folder.back() == '/' ? folder + name : folder + "/" + name;
}

std::string FileSystem::parent(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string FileSystem::fileName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string FileSystem::stem(const std::string& path) {
  const std::string name = fileName(path);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string FileSystem::extension(const std::string& path) {
  const std::string name = fileName(path);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
}

std::vector<std::string> FileSystem::listFiles(const std::string& folder, const std::string& extension) {
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) throw Error(folder + ": cannot list the folder (" + std::strerror(errno) + ")");
  std::vector<std::string> names;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name.size() > extension.size() &&
        name.compare(name.size() - extension.size(), extension.size(), extension) == 0 && isFile(join(folder, name))) {
      names.push_back(name);
    }
  }
  ::closedir(dir);
  std::sort(names.begin(), names.end());
  return names;
}

std::string FileSystem::temporaryDirectory() {
  const char* dir = std::getenv("TMPDIR");
  return dir && *dir ? dir : "/tmp";
}

}  // namespace hv
