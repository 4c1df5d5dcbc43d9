// Shared by the command-line tests: runs the handview binary of this build with ARGS and returns its exit
// code and everything it printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

namespace hv::test {

struct CliResult {
  int code;
  std::string output;
};

inline CliResult runCli(const std::string& args) {
  const std::string command = std::string(HV_CLI_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

}  // namespace hv::test
