#include "core/learning/tile_coder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace acrl {
namespace {

// q / n for q >= 0, by a multiplication and one correction: integer division by a value
// known only at run time costs tens of cycles, and the tile coder needs eight per state.
inline int divide(int q, int n, double invN) {
  int t = static_cast<int>(q * invN);
  if (t * n > q) --t;
  if ((t + 1) * n <= q) ++t;
  return t;
}

}  // namespace

TileCoder::TileCoder(TileCoderConfig config) : m_config(std::move(config)) {
  if (m_config.numTilings <= 0) throw std::invalid_argument("tile coder: numTilings must be > 0");
  if (m_config.resolutions.empty())
    throw std::invalid_argument("tile coder: at least one resolution is needed");
  std::int64_t offset = 0;
  for (int r : m_config.resolutions) {
    if (r <= 0 || r > 46340)
      throw std::invalid_argument("tile coder: resolutions must be in [1, 46340]");
    m_offsets.push_back(static_cast<int>(offset));
    offset += static_cast<std::int64_t>(m_config.numTilings) * (r + 1) * (r + 1);
    if (offset >= (std::int64_t{1} << 31) - 1)
      throw std::invalid_argument("tile coder: more features than an int can index");
  }
  m_numFeatures = static_cast<int>(offset) + (m_config.bias ? 1 : 0);
  m_numActive =
      m_config.numTilings * static_cast<int>(m_config.resolutions.size()) + (m_config.bias ? 1 : 0);
}

void TileCoder::activeFeatures(double s0, double s1, int* active) const {
  const int n = m_config.numTilings;
  // clamp, and read NaN as 0, so that a bad input can never index outside the weights
  s0 = s0 >= 0.0 ? std::min(s0, 1.0) : 0.0;
  s1 = s1 >= 0.0 ? std::min(s1, 1.0) : 0.0;
  const double invN = 1.0 / n;
  int k = 0;
  for (std::size_t j = 0; j < m_config.resolutions.size(); ++j) {
    const int r = m_config.resolutions[j];
    const int side = r + 1;
    // position in units of 1/n of a tile: q = n·tile + rem. Tiling t adds t units, so its tile
    // index is tile + 1 once t >= n - rem, else tile (no division inside the loop).
    const int q0 = static_cast<int>(s0 * r * n);  // s >= 0: truncation is floor
    const int q1 = static_cast<int>(s1 * r * n);
    const int tile0 = divide(q0, n, invN), tile1 = divide(q1, n, invN);
    const int step0 = n - (q0 - tile0 * n),
              step1 = n - (q1 - tile1 * n);  // first tiling past an edge
    const int area = side * side;
    const int first = m_offsets[j] + tile0 * side + tile1;  // tiling 0's feature
    // tiling t steps over the edge along dimension d once t >= step_d: one row (side) in
    // dimension 0, one column in dimension 1. Written without branches, so that the loop
    // vectorises and no branch depends on where the state lies in its tile.
    for (int t = 0; t < n; ++t)
      active[k + t] = first + t * area + (t >= step0 ? side : 0) + (t >= step1 ? 1 : 0);
    k += n;
  }
  if (m_config.bias) active[k] = m_numFeatures - 1;
}

std::vector<int> TileCoder::activeFeatures(double s0, double s1) const {
  std::vector<int> active(static_cast<std::size_t>(m_numActive));
  activeFeatures(s0, s1, active.data());
  return active;
}

}  // namespace acrl
