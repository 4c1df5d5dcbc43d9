// handview: the command line (subcommands follow shared/design/cli.md as they are built).
#include "hv/Version.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"handview: 3D hand pose from depth images with virtual view selection.\n"
               "Examples:\n  handview --version\n  handview info RECORDING   (coming with the recordings work)",
               "handview"};
  bool version = false;
  app.add_flag("--version", version, "Print the versions of HandView and its libraries");
  app.require_subcommand(0, 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2 (cli.md)
  }
  if (version) {
    std::cout << "handview " << hv::handViewVersion() << " (LibTorch " << hv::torchVersion()
              << ", CUDA kernels " << (hv::builtWithCuda() ? "built" : "not built") << ")\n";
    return 0;
  }
  std::cout << app.help();
  return 0;
}
