#pragma once

// Seeded random streams. Every random draw in the suite comes from an Rng
// built from a seed that is derived, never from time or process ids:
//   episode seed = mix(base seed, episode index)
//   stream seed  = mix(episode seed, FNV-1a hash of the component's name)
// where mix() is one SplitMix64 step over the xor of its inputs (Steele et
// al., "Fast splittable pseudorandom number generators", 2014). The
// generator is xoshiro256** (Blackman & Vigna), seeded through SplitMix64;
// uniform doubles take the top 53 bits; normals come from Box-Muller. All of
// it is written out here rather than taken from <random>, whose distributions
// differ between standard libraries.

#include <array>
#include <cstdint>
#include <string_view>

namespace hydestoc {

/// One SplitMix64 step: advances `state` and returns the next output.
std::uint64_t splitmix64(std::uint64_t& state);

/// Mixes two 64-bit values into a well-spread seed.
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

/// The seed of episode `index` of a campaign with seed `base_seed`.
std::uint64_t episode_seed(std::uint64_t base_seed, std::uint64_t index);

/// The seed of the stream that component `name` draws from in an episode.
std::uint64_t stream_seed(std::uint64_t episode_seed, std::string_view name);

/// xoshiro256**: a small, fast generator with 256 bits of state. Copyable
/// (a copy continues the same sequence).
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed);
  /// Continues from a state() taken earlier (a checkpoint).
  static Rng from_state(const State& state);
  State state() const { return s_; }

  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Standard normal.
  double normal();
  /// True with probability p.
  bool bernoulli(double p);

 private:
  State s_;
};

}  // namespace hydestoc
