// Saving without ever leaving a half-written file: write next to the target, then rename over it.
#pragma once

#include <string>

namespace hv {

class AtomicFile {
 public:
  // Where to write first: beside the target, so that the rename stays on one file system. `suffix` lets
  // writers that choose the format from the extension keep it (".part.png").
  static std::string temporaryPath(const std::string& path, const std::string& suffix = ".part");
  // Renames the written temporary file over `path`; on failure removes it and throws hv::Error naming `path`.
  static void commit(const std::string& temporary, const std::string& path);
  // The whole of `text` into `path` through a temporary file flushed to disk; hv::Error naming `path`
  // on failure, with the previous file left as it was.
  static void writeText(const std::string& path, const std::string& text);
  // Removes the temporary file and throws hv::Error("<path>: <problem>").
  [[noreturn]] static void abandon(const std::string& temporary, const std::string& path, const std::string& problem);
};

}  // namespace hv
