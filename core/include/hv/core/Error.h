// The one exception type HandView throws at its boundaries: the message names the input and the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace hv {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The GPU had too little free memory for what was asked (a batch too large for the card): the same work in
// smaller pieces may succeed. The pipeline has released what it cached before throwing this.
class GpuMemoryError : public Error {
 public:
  using Error::Error;
};

}  // namespace hv
