#pragma once

#include <cstdint>
#include <vector>

namespace acrl {

/// Shape of the tile coding (docs/design.md section 3.3, Tile coding: the Pilarski lab's standard).
struct TileCoderConfig {
  int numTilings = 25;                            ///< tilings per resolution
  std::vector<int> resolutions = {5, 8, 12, 20};  ///< tiles per unit along each dimension
  bool bias = true;                               ///< one always-on feature
};

/// Tile coder over a 2-D state in [0, 1]^2 (EMG, normalised angle), without hashing.
///
/// Tiling t at resolution r is offset by t / numTilings of a tile along both dimensions, so a
/// coordinate x falls in tile floor(x·r + t/numTilings). That index runs over 0..r, giving
/// (r + 1)^2 tiles per tiling. The computation is done in integers of 1/numTilings of a tile,
/// floor((floor(x·r·numTilings) + t) / numTilings), which is the same value without a
/// floating-point rounding per tiling.
///
/// Memory = sum over resolutions of numTilings·(r + 1)^2, plus 1 for the bias (18176 by default);
/// exactly numActive() = numTilings·|resolutions| + 1 features are active (101 by default).
/// Immutable after construction, so one instance may be shared between threads.
class TileCoder {
 public:
  /// Throws std::invalid_argument for a non-positive tiling count or resolution.
  explicit TileCoder(TileCoderConfig config = {});

  /// Total number of features (the weight-vector length).
  int numFeatures() const { return m_numFeatures; }
  /// Number of active features for every state (the paper's m).
  int numActive() const { return m_numActive; }

  /// Writes the numActive() active feature indices for state (s0, s1) into `active`, which
  /// must hold numActive() entries. Inputs are clamped to [0, 1] (NaN reads as 0).
  /// Allocates nothing.
  void activeFeatures(double s0, double s1, int* active) const;

  /// Convenience form that allocates; for tests and tools, not the control step.
  std::vector<int> activeFeatures(double s0, double s1) const;

  const TileCoderConfig& config() const { return m_config; }

 private:
  TileCoderConfig m_config;
  std::vector<int> m_offsets;  // first feature index of each resolution's block
  int m_numFeatures = 0;
  int m_numActive = 0;
};

}  // namespace acrl
