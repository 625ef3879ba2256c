#include "core/rng.h"

#include <cmath>
#include <numbers>

namespace mtac {
namespace {

uint64_t SplitMix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(uint64_t seed) {
  uint64_t x = seed;
  for (auto& s : state_) s = SplitMix64(x);
}

uint64_t Rng::NextU64() {
  const uint64_t result = Rotl(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = Rotl(state_[3], 45);
  return result;
}

double Rng::Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double Rng::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

int64_t Rng::UniformInt(int64_t lo, int64_t hi) {
  const uint64_t range = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo) + 1;
  if (range == 0) return static_cast<int64_t>(NextU64());  // the full 64-bit range
  // Lemire's nearly divisionless method.
  __uint128_t m = static_cast<__uint128_t>(NextU64()) * range;
  uint64_t low = static_cast<uint64_t>(m);
  if (low < range) {
    const uint64_t threshold = (0 - range) % range;
    while (low < threshold) {
      m = static_cast<__uint128_t>(NextU64()) * range;
      low = static_cast<uint64_t>(m);
    }
  }
  return lo + static_cast<int64_t>(m >> 64);
}

double Rng::Normal() {
  if (has_cached_normal_) {
    has_cached_normal_ = false;
    return cached_normal_;
  }
  double u1 = Uniform01();
  while (u1 <= 0.0) u1 = Uniform01();
  const double u2 = Uniform01();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = 2.0 * std::numbers::pi * u2;
  cached_normal_ = r * std::sin(theta);
  has_cached_normal_ = true;
  return r * std::cos(theta);
}

void Rng::set_state(const State& state) {
  state_ = state;
  has_cached_normal_ = false;
  cached_normal_ = 0.0;
}

void Rng::set_cached_normal(bool has, double value) {
  has_cached_normal_ = has;
  cached_normal_ = value;
}

uint64_t DeriveSeed(uint64_t seed, std::string_view purpose, uint64_t index) {
  // FNV-1a over the purpose, then splitmix64 mixing of (seed, purpose hash, index).
  uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : purpose) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  uint64_t x = seed;
  uint64_t a = SplitMix64(x);
  x ^= h;
  uint64_t b = SplitMix64(x);
  x ^= index * 0xD1B54A32D192ED03ull;
  uint64_t c = SplitMix64(x);
  return a ^ Rotl(b, 21) ^ Rotl(c, 42);
}

Rng MakeRng(uint64_t seed, std::string_view purpose, uint64_t index) {
  return Rng(DeriveSeed(seed, purpose, index));
}

}  // namespace mtac
