// The one exception type HandView throws at its boundaries: the message names the input and the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace hv {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hv
