// The torch modules a ModelBundle owns (for the pipeline, the trainer and the tests; needs LibTorch).
#pragma once

#include "nn/A2J.h"
#include "nn/StudentConfidenceNet.h"
#include "nn/TeacherConfidenceNet.h"

namespace hv::nn {

struct ModelNetworks {
  A2J a2j{nullptr};
  TeacherConfidenceNet teacher{nullptr};
  StudentConfidenceNet student{nullptr};  // empty when the bundle has none

  // Official checkpoint prefixes: MultiviewA2J = "a2j." + "conf_fuse_net."; ConfNet has none.
  static constexpr const char* kA2JPrefix = "a2j.";
  static constexpr const char* kTeacherPrefix = "conf_fuse_net.";
};

}  // namespace hv::nn
