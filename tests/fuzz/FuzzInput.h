// Shared by the fuzz targets: the input as a file in a private folder (the parsers read files).
#pragma once

#include "hv/core/FileSystem.h"

#include <unistd.h>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace hv::fuzz {

inline std::string folder() {
  static const std::string dir = [] {
    const std::string d = FileSystem::join(FileSystem::temporaryDirectory(), "hv_fuzz_" + std::to_string(::getpid()));
    FileSystem::makeDirectories(d);
    return d;
  }();
  return dir;
}

inline std::string writeFile(const std::string& name, const void* data, size_t size) {
  const std::string path = FileSystem::join(folder(), name);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string writeInput(const std::string& name, const std::uint8_t* data, size_t size) {
  return writeFile(name, data, size);
}

}  // namespace hv::fuzz
