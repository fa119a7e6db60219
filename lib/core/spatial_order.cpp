#include "core/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>

namespace cm {

namespace {

// Spreads the low 10 bits of v to every third bit.
constexpr std::uint32_t spread3(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// spread3 of every cell coordinate 0 .. 1023 (4 KiB, in L1 while the codes are computed).
struct SpreadTable {
  std::uint32_t bits[1024];
  constexpr SpreadTable() : bits() {
    for (std::uint32_t v = 0; v < 1024; ++v) bits[v] = spread3(v);
  }
};
constexpr SpreadTable kSpread;

std::uint32_t interleave3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return kSpread.bits[x] | kSpread.bits[y] << 1 | kSpread.bits[z] << 2;
}

// The cell coordinates of one point: floor((x - lo) / cell) for x >= lo (every point, lo being the
// minimum), clamped to 1023. Reciprocal: a power-of-two cell, whose exact reciprocal gives the
// correctly rounded quotient, the same double as the division. The truncating cast is the floor as
// the quotient is >= 0, without the libm call std::floor costs on baseline x86-64.
template <bool Reciprocal>
std::uint32_t cell_code(const double* p, const double lo[3], double cell, double inv_cell) {
  std::uint32_t q[3];
  for (int k = 0; k < 3; ++k) {
    const double d = p[k] - lo[k];
    q[k] = std::min(static_cast<std::uint32_t>(Reciprocal ? d * inv_cell : d / cell), 1023u);
  }
  return interleave3(q[0], q[1], q[2]);
}

// One pass over the points: key[i] = (code << 32) | i and the histograms of the code's first
// `Histograms` digits of `width` bits (count + d * 2^width for digit d). Returns the OR of all codes.
template <bool Reciprocal, int Histograms>
std::uint32_t keys_and_histograms(const PointsRef& points, const double lo[3], double cell, double inv_cell,
                                  std::uint64_t* key, int* count, int width) {
  const int n = static_cast<int>(points.rows());
  const double* data = points.data();
  const Eigen::Index stride = points.outerStride();
  const std::uint32_t mask = (1u << width) - 1;
  std::uint32_t used = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t code = cell_code<Reciprocal>(data + i * stride, lo, cell, inv_cell);
    used |= code;
    key[i] = std::uint64_t(code) << 32 | static_cast<std::uint32_t>(i);
    for (int d = 0; d < Histograms; ++d) ++count[(std::size_t(d) << width) + ((code >> (d * width)) & mask)];
  }
  return used;
}

template <bool Reciprocal>
std::uint32_t keys_and_histograms(int histograms, const PointsRef& points, const double lo[3], double cell,
                                  double inv_cell, std::uint64_t* key, int* count, int width) {
  return histograms == 1 ? keys_and_histograms<Reciprocal, 1>(points, lo, cell, inv_cell, key, count, width)
                         : keys_and_histograms<Reciprocal, 2>(points, lo, cell, inv_cell, key, count, width);
}

}  // namespace

std::uint32_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread3(x) | (spread3(y) << 1) | (spread3(z) << 2);
}

std::vector<int> spatial_order(const PointsRef& points, double cell_mm) {
  const int n = static_cast<int>(points.rows());
  std::vector<int> order(n);
  const auto input_order = [&order] {
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    return order;
  };
  if (n < 2) return input_order();
  // The box and whether some coordinate is NaN (which min and max skip) or infinite, in one pass.
  double lo[3], hi[3];
  bool nan = false;
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = points(0, k);
  for (int i = 0; i < n; ++i) {
    const double* p = points.data() + i * points.outerStride();
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
      nan |= p[k] != p[k];
    }
  }
  for (int k = 0; k < 3; ++k) nan |= !std::isfinite(lo[k]) || !std::isfinite(hi[k]);  // or infinite
  if (nan) return input_order();                                                      // not finite
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const double cell = std::max(cell_mm, extent / 1023.0);
  if (!(cell > 0) || !std::isfinite(cell)) return input_order();  // all points equal, or no usable cell
  int exponent = 0;
  const bool reciprocal = std::frexp(cell, &exponent) == 0.5;
  const double inv_cell = 1.0 / cell;
  // The code's highest bit comes from the largest cell coordinate on some axis, that of hi (cell_code
  // is monotone in each coordinate): the radix widths are known before the codes are computed.
  const std::uint32_t top =
      reciprocal ? cell_code<true>(hi, lo, cell, inv_cell) : cell_code<false>(hi, lo, cell, inv_cell);
  int bits = 0;
  while (bits < 30 && (top >> bits) != 0) ++bits;
  if (bits == 0) return input_order();  // every point in one cell
  // LSD radix sort of the (code, row) pairs by code, over the code's used bits only, in as few passes
  // of at most 12 bits as they need (a brain at 1 mm cells: 24 bits, 2 passes; at most 30 bits, 3).
  // Each pass is stable, so ties keep input order; the pairs carry their code, so each pass reads
  // them in sequence. The first two digits' histograms come with the codes, a third's after; the
  // last pass writes the rows straight into the order.
  const int passes = (bits + 11) / 12, width = (bits + passes - 1) / passes;
  const std::uint64_t mask = (std::uint64_t(1) << width) - 1;
  std::unique_ptr<std::uint64_t[]> key(new std::uint64_t[n]), next(new std::uint64_t[n]);
  std::vector<int> count(std::size_t(passes) << width, 0);
  const int histograms = std::min(passes, 2);
  const std::uint32_t used =
      reciprocal ? keys_and_histograms<true>(histograms, points, lo, cell, inv_cell, key.get(), count.data(), width)
                 : keys_and_histograms<false>(histograms, points, lo, cell, inv_cell, key.get(), count.data(), width);
  if ((used >> bits) != 0) throw std::logic_error("spatial_order: a cell code above the box's largest");
  for (int p = histograms; p < passes; ++p)
    for (int i = 0; i < n; ++i) ++count[(std::size_t(p) << width) + ((key[i] >> (32 + p * width)) & mask)];
  for (int p = 0; p < passes; ++p) {
    int* c = count.data() + (std::size_t(p) << width);
    for (int b = 0, start = 0; b < (1 << width); ++b) {
      const int m = c[b];
      c[b] = start;
      start += m;
    }
    const int shift = 32 + p * width;
    if (p + 1 < passes) {
      for (int k = 0; k < n; ++k) next[c[(key[k] >> shift) & mask]++] = key[k];
      key.swap(next);
    } else {
      for (int k = 0; k < n; ++k) order[c[(key[k] >> shift) & mask]++] = static_cast<int>(key[k] & 0xffffffffu);
    }
  }
  return order;
}

}  // namespace cm
