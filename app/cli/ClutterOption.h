// The --clutter option of `handview synth` and `handview train`: one help text and one check, so that both
// commands accept and refuse the same lists.
#pragma once

#include "hv/core/Error.h"
#include "hv/core/SyntheticRecording.h"

#include <CLI/CLI.hpp>
#include <string>

namespace hv::cli {

inline CLI::Option* addClutterOption(CLI::App* command, std::string& clutter, const std::string& defaultText) {
  return command
      ->add_option("--clutter", clutter,
                   "What makes the hand hard to find in synthetic data: none, all, or a comma list of forearm, "
                   "torso, table, second-hand, border, holes (default: " +
                       defaultText + ")")
      ->check([](const std::string& names) {
        try {
          hv::SceneClutter::fromNames(names);
          return std::string();
        } catch (const hv::Error& e) {
          return std::string(e.what());
        }
      });
}

}  // namespace hv::cli
