#pragma once

#include <cstdint>
#include <random>

namespace acrl {

/// Streams of a run that draw random numbers. Each gets its own generator, so that, for
/// example, switching the feedback source does not change the agent's exploration noise.
enum class RngStream : std::uint64_t {
  kAgent = 1,
  kEmg = 2,
  kTrainer = 3,
  kRandomizer = 4,       ///< the condition order of a study's participants
  kParticipantCode = 5,  ///< a study's pseudonymous participant codes
  kPopulation = 6,       ///< drawing a study's simulated participants from their population
  kReactionDelay = 7,    ///< a simulated participant's delay at each set-point change
  kArtefact = 8,         ///< their EMG's spikes and drop-outs
  kPressBalance = 9,     ///< whether a press goes to their favoured button (rewardBias)
};

/// Deterministic random numbers for one stream of one run.
///
/// The engine (std::mt19937_64) is fully specified by the C++ standard; the uniform and
/// normal transforms are our own, so a seed gives the same numbers with every standard
/// library. Not thread-safe: one instance per thread.
class Rng {
 public:
  /// Seeds the stream `stream` of the run seeded with `seed`.
  Rng(std::uint64_t seed, RngStream stream);

  /// Uniform on [0, 1), 53 random bits.
  double uniform();
  /// Standard normal N(0, 1), by the Box-Muller transform: each pair of uniforms gives two
  /// normals, the second kept for the next call.
  double normal();
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// Uniform on {0, ..., n - 1} for n >= 1, without modulo bias (rejection sampling).
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 m_engine;
  double m_spare = 0.0;
  bool m_hasSpare = false;
};

/// Mixes a seed and a stream id into a well-spread 64-bit seed (SplitMix64 finaliser).
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace acrl
