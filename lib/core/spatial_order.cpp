#include "core/spatial_order.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

std::uint32_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread3(x) | (spread3(y) << 1) | (spread3(z) << 2);
}

std::vector<int> spatial_order(const PointsRef& points, double cell_mm) {
  const int n = static_cast<int>(points.rows());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  if (n < 2) return order;
  const Eigen::RowVector3d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  const double extent = (hi - lo).maxCoeff();
  const double cell = std::max(cell_mm, extent / 1023.0);
  if (!(cell > 0) || !std::isfinite(cell)) return order;  // all points equal, or not finite: keep the input order
  std::vector<std::uint32_t> code(n);
  for (int i = 0; i < n; ++i) {
    std::uint32_t q[3];
    for (int k = 0; k < 3; ++k) {
      // floor, clamped to [0, 1023], NaN to 0: c >= 0 (lo is the minimum), so the truncating cast is
      // the floor, without the libm call std::floor costs on baseline x86-64.
      const double c = (points(i, k) - lo[k]) / cell;
      q[k] = c >= 0 && c < 1023 ? static_cast<std::uint32_t>(c) : c >= 1023 ? 1023u : 0u;
    }
    code[i] = morton_code(q[0], q[1], q[2]);
  }
  // LSD radix sort of the 30-bit codes, 3 passes of 10 bits; each pass is stable, so ties keep input order.
  std::vector<int> next(n);
  std::vector<int> count(1025);
  for (int shift = 0; shift < 30; shift += 10) {
    std::fill(count.begin(), count.end(), 0);
    for (int i : order) ++count[((code[i] >> shift) & 1023u) + 1];
    for (int b = 0; b < 1024; ++b) count[b + 1] += count[b];
    for (int i : order) next[count[(code[i] >> shift) & 1023u]++] = i;
    order.swap(next);
  }
  return order;
}

}  // namespace cm
