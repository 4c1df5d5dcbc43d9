// Internal to hv_core: one well-mixed 64-bit seed per (seed, index) pair (splitmix64), so that a stream
// for item i never depends on items before it (synthetic frames, training batches, dropout masks).
#pragma once

#include <cstdint>

namespace hv {

inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace hv
