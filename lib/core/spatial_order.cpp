#include "core/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>

#include "core/split_in_two.h"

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

// Rows [begin, end): key[i] = (code << 32) | i and, in count + d * 2^width, the histogram of the
// code's digit d of `width` bits for d < Histograms. Returns the OR of their codes.
template <bool Reciprocal, int Histograms>
std::uint32_t keys_and_histograms(const PointsRef& points, size_t begin, size_t end, const double lo[3], double cell,
                                  double inv_cell, std::uint64_t* key, int* count, int width) {
  const double* data = points.data();
  const Eigen::Index stride = points.outerStride();
  const std::uint32_t mask = (1u << width) - 1;
  std::uint32_t used = 0;
  for (size_t i = begin; i < end; ++i) {
    const std::uint32_t code = cell_code<Reciprocal>(data + i * stride, lo, cell, inv_cell);
    used |= code;
    key[i] = std::uint64_t(code) << 32 | static_cast<std::uint32_t>(i);
    for (int d = 0; d < Histograms; ++d) ++count[(size_t(d) << width) + ((code >> (d * width)) & mask)];
  }
  return used;
}

template <bool Reciprocal>
std::uint32_t keys_and_histograms(int histograms, const PointsRef& points, size_t begin, size_t end, const double lo[3],
                                  double cell, double inv_cell, std::uint64_t* key, int* count, int width) {
  return histograms == 1
             ? keys_and_histograms<Reciprocal, 1>(points, begin, end, lo, cell, inv_cell, key, count, width)
             : keys_and_histograms<Reciprocal, 2>(points, begin, end, lo, cell, inv_cell, key, count, width);
}

}  // namespace

std::uint32_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread3(x) | (spread3(y) << 1) | (spread3(z) << 2);
}

std::vector<int> spatial_order(const PointsRef& points, double cell_mm) {
  const size_t n = static_cast<size_t>(points.rows());
  std::vector<int> order(n);
  const auto input_order = [&order] {
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    return order;
  };
  if (n < 2) return input_order();
  // Every pass below runs in two halves of its input (core/split_in_two.h) on large inputs, each
  // half with its own box, histograms and bucket offsets: the same result as one pass.
  constexpr size_t kSplitRows = size_t(1) << 15;
  const size_t mid = split_point(n, kSplitRows);
  const auto half = [mid](size_t begin) { return begin < mid ? 0 : 1; };
  // The box and whether some coordinate is NaN (which min and max skip) or infinite.
  double lo[2][3], hi[2][3];
  bool nan[2] = {false, false};
  split_in_two(n, kSplitRows, [&](size_t begin, size_t end) {
    double l[3], h[3];  // local: the halves' results share a cache line
    bool bad = false;
    for (int k = 0; k < 3; ++k) l[k] = h[k] = points(Eigen::Index(begin), k);
    for (size_t i = begin; i < end; ++i) {
      const double* p = points.data() + i * points.outerStride();
      for (int k = 0; k < 3; ++k) {
        l[k] = std::min(l[k], p[k]);
        h[k] = std::max(h[k], p[k]);
        bad |= p[k] != p[k];
      }
    }
    std::copy(l, l + 3, lo[half(begin)]);
    std::copy(h, h + 3, hi[half(begin)]);
    nan[half(begin)] = bad;
  });
  const int halves = mid < n ? 2 : 1;
  bool not_finite = nan[0] || nan[1];
  for (int t = 1; t < halves; ++t)
    for (int k = 0; k < 3; ++k) {
      lo[0][k] = std::min(lo[0][k], lo[t][k]);
      hi[0][k] = std::max(hi[0][k], hi[t][k]);
    }
  for (int k = 0; k < 3; ++k) not_finite |= !std::isfinite(lo[0][k]) || !std::isfinite(hi[0][k]);  // or infinite
  if (not_finite) return input_order();
  const double* box_lo = lo[0];
  const double extent = std::max({hi[0][0] - box_lo[0], hi[0][1] - box_lo[1], hi[0][2] - box_lo[2]});
  const double cell = std::max(cell_mm, extent / 1023.0);
  if (!(cell > 0) || !std::isfinite(cell)) return input_order();  // all points equal, or no usable cell
  int exponent = 0;
  const bool reciprocal = std::frexp(cell, &exponent) == 0.5;
  const double inv_cell = 1.0 / cell;
  // The code's highest bit comes from the largest cell coordinate on some axis, that of hi (cell_code
  // is monotone in each coordinate): the radix widths are known before the codes are computed.
  const std::uint32_t top =
      reciprocal ? cell_code<true>(hi[0], box_lo, cell, inv_cell) : cell_code<false>(hi[0], box_lo, cell, inv_cell);
  int bits = 0;
  while (bits < 30 && (top >> bits) != 0) ++bits;
  if (bits == 0) return input_order();  // every point in one cell
  // LSD radix sort of the (code, row) pairs by code, over the code's used bits only, in as few passes
  // of at most 12 bits as they need (a brain at 1 mm cells: 24 bits, 2 passes; at most 30 bits, 3).
  // Each pass is stable, so ties keep input order; the pairs carry their code, so each pass reads
  // them in sequence. The first two digits' histograms come with the codes (per half), a third's
  // after. The first pass runs in halves, the half from mid on starting each bucket after the first
  // half's entries; the others run on this thread (in halves they gained nothing measurable on two
  // free cores and cost a counting of the next digit by output half). The last pass writes the rows
  // straight into the order.
  const int passes = (bits + 11) / 12, width = (bits + passes - 1) / passes;
  const size_t buckets = size_t(1) << width;
  const std::uint64_t mask = buckets - 1;
  std::unique_ptr<std::uint64_t[]> key(new std::uint64_t[n]), next(new std::uint64_t[n]);
  // count[t][d]: half t's histogram of digit d (d < 2); count[2][0]: all rows' of digit 2.
  std::vector<int> count(6 * buckets, 0), offset(2 * buckets);
  const auto counts = [&](int t, int d) { return count.data() + (2 * t + d) * buckets; };
  const int histograms = std::min(passes, 2);
  std::uint32_t used[2] = {0, 0};
  split_in_two(n, kSplitRows, [&](size_t begin, size_t end) {
    const int t = half(begin);
    used[t] = reciprocal ? keys_and_histograms<true>(histograms, points, begin, end, box_lo, cell, inv_cell, key.get(),
                                                     counts(t, 0), width)
                         : keys_and_histograms<false>(histograms, points, begin, end, box_lo, cell, inv_cell, key.get(),
                                                      counts(t, 0), width);
  });
  if (((used[0] | used[1]) >> bits) != 0) throw std::logic_error("spatial_order: a cell code above the box's largest");
  if (passes == 3)
    for (size_t i = 0; i < n; ++i) ++counts(2, 0)[(key[i] >> (32 + 2 * width)) & mask];
  for (int p = 0; p < passes; ++p) {
    // The bucket offsets: of each half for the first pass, of all rows (offset[0]) for the others.
    for (size_t b = 0, start = 0; b < buckets; ++b) {
      offset[b] = static_cast<int>(start);
      if (p == 0) {
        offset[buckets + b] = static_cast<int>(start + static_cast<size_t>(counts(0, 0)[b]));
        start += static_cast<size_t>(counts(0, 0)[b] + counts(1, 0)[b]);
      } else {
        start += static_cast<size_t>(p == 1 ? counts(0, 1)[b] + counts(1, 1)[b] : counts(2, 0)[b]);
      }
    }
    const int shift = 32 + p * width;
    const bool last = p + 1 == passes;
    const auto scatter = [&](size_t begin, size_t end) {
      int* at = offset.data() + (p == 0 ? half(begin) : 0) * buckets;
      if (last)
        for (size_t k = begin; k < end; ++k)
          order[at[(key[k] >> shift) & mask]++] = static_cast<int>(key[k] & 0xffffffffu);
      else
        for (size_t k = begin; k < end; ++k) next[at[(key[k] >> shift) & mask]++] = key[k];
    };
    if (p == 0)
      split_in_two(n, kSplitRows, scatter);
    else
      scatter(0, n);
    if (!last) key.swap(next);
  }
  return order;
}

}  // namespace cm
