#include "core/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace cm {

namespace {

// Spreads the low 10 bits of v to every third bit.
std::uint32_t spread3(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// morton_code, inlined into spatial_order's loop.
std::uint32_t interleave3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread3(x) | (spread3(y) << 1) | (spread3(z) << 2);
}

}  // namespace

std::uint32_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) { return interleave3(x, y, z); }

std::vector<int> spatial_order(const PointsRef& points, double cell_mm) {
  const int n = static_cast<int>(points.rows());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  if (n < 2) return order;
  const Eigen::RowVector3d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  const double extent = (hi - lo).maxCoeff();
  const double cell = std::max(cell_mm, extent / 1023.0);
  if (!(cell > 0) || !std::isfinite(cell)) return order;  // all points equal, or not finite: keep the input order
  // A power-of-two cell (1 mm, the default, unless the box is coarsened) has an exact reciprocal: the
  // product is then the correctly rounded quotient, the same double as the division.
  int exponent = 0;
  const bool exact_reciprocal = std::frexp(cell, &exponent) == 0.5;
  const double inv_cell = 1.0 / cell;
  // (code, row) pairs, the code in the high half; `used` has every bit some code sets.
  std::vector<std::uint64_t> key(n), next(n);
  std::uint32_t used = 0;
  for (int i = 0; i < n; ++i) {
    std::uint32_t q[3];
    for (int k = 0; k < 3; ++k) {
      // floor, clamped to [0, 1023], NaN to 0: c >= 0 (lo is the minimum), so the truncating cast is
      // the floor, without the libm call std::floor costs on baseline x86-64.
      const double d = points(i, k) - lo[k], c = exact_reciprocal ? d * inv_cell : d / cell;
      q[k] = c >= 0 && c < 1023 ? static_cast<std::uint32_t>(c) : c >= 1023 ? 1023u : 0u;
    }
    const std::uint32_t code = interleave3(q[0], q[1], q[2]);
    used |= code;
    key[i] = std::uint64_t(code) << 32 | static_cast<std::uint32_t>(i);
  }
  // LSD radix sort of the pairs by code, over the code's used bits only, in as few passes of at most
  // 12 bits as they need (a brain at 1 mm cells: 24 bits, 2 passes; at most 30 bits, 3). Each pass is
  // stable, so ties keep input order; the pairs carry their code, so each pass reads them in sequence.
  int bits = 0;
  while (bits < 30 && (used >> bits) != 0) ++bits;
  const int passes = (bits + 11) / 12, width = passes > 0 ? (bits + passes - 1) / passes : 0;
  const std::uint64_t mask = (std::uint64_t(1) << width) - 1;
  std::vector<int> count(std::size_t(passes) << width, 0);  // all passes' histograms, in one read of the keys
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < passes; ++p) ++count[(std::size_t(p) << width) + ((key[i] >> (32 + p * width)) & mask)];
  for (int p = 0; p < passes; ++p) {
    int* c = count.data() + (std::size_t(p) << width);
    for (int b = 0, start = 0; b < (1 << width); ++b) {
      const int m = c[b];
      c[b] = start;
      start += m;
    }
    const int shift = 32 + p * width;
    for (int k = 0; k < n; ++k) next[c[(key[k] >> shift) & mask]++] = key[k];
    key.swap(next);
  }
  for (int k = 0; k < n; ++k) order[k] = static_cast<int>(key[k] & 0xffffffffu);
  return order;
}

}  // namespace cm
