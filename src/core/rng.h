#pragma once
// Seeded random streams. There is no global generator: every stream is derived from
// (config seed, purpose, index), e.g. MakeRng(seed, "terrain", tile_index), so results never
// depend on thread count or call order. The engine is xoshiro256** (Blackman and Vigna), whose
// 256-bit state is saved in checkpoints as four uint64 values.

#include <array>
#include <cstdint>
#include <string_view>

namespace mtac {

class Rng {
 public:
  using State = std::array<uint64_t, 4>;
  using result_type = uint64_t;  // std::uniform_random_bit_generator compatible

  // Seeds the state from one 64-bit value through splitmix64 (never all-zero).
  explicit Rng(uint64_t seed = 0);

  uint64_t NextU64();
  uint64_t operator()() { return NextU64(); }
  static constexpr uint64_t min() { return 0; }
  static constexpr uint64_t max() { return ~uint64_t{0}; }

  // Uniform double in [0, 1) with 53 random bits.
  double Uniform01();
  // Uniform double in [lo, hi).
  double Uniform(double lo, double hi);
  // Uniform integer in [lo, hi] (both inclusive), unbiased (Lemire's rejection method).
  int64_t UniformInt(int64_t lo, int64_t hi);
  // Standard normal (Box-Muller, both values used; the cached second value is part of the state).
  double Normal();

  const State& state() const { return state_; }
  // Restores a state saved with state(); clears the cached normal.
  void set_state(const State& state);
  bool has_cached_normal() const { return has_cached_normal_; }
  double cached_normal() const { return cached_normal_; }
  void set_cached_normal(bool has, double value);

 private:
  State state_{};
  bool has_cached_normal_ = false;
  double cached_normal_ = 0.0;
};

// A 64-bit hash of (seed, purpose, index) used to seed a stream; stable across platforms.
uint64_t DeriveSeed(uint64_t seed, std::string_view purpose, uint64_t index = 0);

// The stream for one purpose and index, e.g. MakeRng(seed, "terrain", tile_index).
Rng MakeRng(uint64_t seed, std::string_view purpose, uint64_t index = 0);

}  // namespace mtac
