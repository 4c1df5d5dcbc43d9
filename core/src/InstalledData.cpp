#include "hv/core/InstalledData.h"

#include "hv/core/FileSystem.h"

#include <unistd.h>
#include <cstdlib>
#include <vector>

namespace hv {
namespace {

// The running program's own file, through /proc (Linux): argv[0] may be a bare name found on $PATH.
std::string executablePath() {
  std::vector<char> buffer(4096);
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  return n > 0 ? std::string(buffer.data(), static_cast<size_t>(n)) : std::string();
}

// The source tree for programs run where they were built; only used when nothing is installed beside them.
std::string sourcePath(const std::string& relative) { return FileSystem::join(HV_SOURCE_DIR, relative); }

}  // namespace

std::string InstalledData::installedDataDirectory() {
  const std::string exe = executablePath();
  if (exe.empty()) return {};
  // HV_DATA_FROM_BINDIR is share/handview relative to bin (GNUInstallDirs), e.g. "../share/handview".
  const std::string data = FileSystem::join(FileSystem::parent(exe), HV_DATA_FROM_BINDIR);
  if (!FileSystem::isDirectory(data)) return {};
  // Without the "bin/.." that messages naming these files would otherwise carry.
  char* resolved = realpath(data.c_str(), nullptr);
  const std::string clean = resolved ? resolved : data;
  std::free(resolved);
  return clean;
}

std::string InstalledData::bundledModelDirectory() {
  if (const char* env = std::getenv("HANDVIEW_MODEL")) return env;
  const std::string installed = installedDataDirectory();
  return installed.empty() ? sourcePath("models/handview-synth-r18")
                           : FileSystem::join(installed, "models/handview-synth-r18");
}

std::string InstalledData::demoRecordingDirectory() {
  const std::string installed = installedDataDirectory();
  return installed.empty() ? sourcePath("resources/demo") : FileSystem::join(installed, "demo");
}

std::string InstalledData::converterScript() {
  const std::string installed = installedDataDirectory();
  return installed.empty() ? sourcePath("tools/convert_official_checkpoint.py")
                           : FileSystem::join(installed, "tools/convert_official_checkpoint.py");
}

std::string InstalledData::translationsDirectory() {
  const std::string installed = installedDataDirectory();
  return installed.empty() ? std::string() : FileSystem::join(installed, "translations");
}

}  // namespace hv
