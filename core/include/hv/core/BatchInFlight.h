// A batch of frames that Pipeline::startBatch has queued on the GPU and Pipeline::finishBatch has not yet
// waited for.
#pragma once

#include <memory>

namespace hv {

class BatchInFlight {
 public:
  BatchInFlight();
  ~BatchInFlight();  // without finishBatch the results are dropped (the GPU work still runs to its end)
  BatchInFlight(BatchInFlight&&) noexcept;
  BatchInFlight& operator=(BatchInFlight&&) noexcept;

  bool pending() const { return state_ != nullptr; }  // false once finished

  struct State;  // opaque: hv_core's GPU path defines it, so that LibTorch's tensors stay out of this header

 private:
  friend class Pipeline;
  std::unique_ptr<State> state_;
};

}  // namespace hv
