// The few file-system operations HandView needs, on POSIX calls instead of std::filesystem: PyTorch's
// wheels (2.5 and later) export their own statically linked copy of libstdc++'s std::filesystem
// (pytorch/pytorch#133437), and our calls bound to it crashed on the GPU machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hv {

class FileSystem {
 public:
  static bool exists(const std::string& path);
  static bool isDirectory(const std::string& path);
  static bool isFile(const std::string& path);
  static std::uint64_t fileSize(const std::string& path);              // throws hv::Error naming the file
  static void makeDirectories(const std::string& path);                // like mkdir -p; throws hv::Error
  static void rename(const std::string& from, const std::string& to);  // throws hv::Error naming `to`
  static void remove(const std::string& path);                         // a file; no error when it is missing
  static void removeAll(const std::string& path);                      // a folder and everything in it
  static std::string join(const std::string& folder, const std::string& name);
  static std::string fileName(const std::string& path);   // "a/b.png" -> "b.png"
  static std::string parent(const std::string& path);     // "a/b.png" -> "a", "b.png" -> "."
  static std::string stem(const std::string& path);       // "a/b.png" -> "b"
  static std::string extension(const std::string& path);  // "a/b.png" -> ".png"
  static std::string temporaryDirectory();                // $TMPDIR or /tmp
  // Names (not paths) of the regular files in `folder` ending in `extension`, sorted; throws hv::Error.
  static std::vector<std::string> listFiles(const std::string& folder, const std::string& extension);
};

}  // namespace hv
