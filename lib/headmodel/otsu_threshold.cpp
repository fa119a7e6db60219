#include "headmodel/otsu_threshold.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm::headmodel {

double otsu_threshold(const std::vector<double>& values, int bins) {
  require_range(bins, 2, 1 << 20, "otsu threshold: bins");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) throw InputError("otsu threshold: the image has no finite values or all voxels are equal");
  std::vector<double> count(size_t(bins), 0.0);
  const double width = (hi - lo) / bins;
  for (double v : values)
    if (std::isfinite(v)) count[size_t(std::min(bins - 1, int((v - lo) / width)))] += 1;
  double total = 0, total_sum = 0;
  for (int b = 0; b < bins; ++b) {
    total += count[size_t(b)];
    total_sum += count[size_t(b)] * (lo + (b + 0.5) * width);
  }
  double w0 = 0, sum0 = 0, best = -1;
  int best_bin = 0;
  for (int b = 0; b < bins - 1; ++b) {  // split after bin b
    w0 += count[size_t(b)];
    sum0 += count[size_t(b)] * (lo + (b + 0.5) * width);
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double d = sum0 / w0 - (total_sum - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) best = between, best_bin = b;
  }
  return lo + (best_bin + 1) * width;
}

}  // namespace cm::headmodel
