#include "stats/prepared_responses.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/input_error.h"
#include "stats_nmi.h"

namespace cm::stats {

int sturges_bins(int n) {
  int p = 0;
  while ((1LL << p) < n) ++p;
  return p + 1;
}

PreparedResponses prepare_responses(const std::vector<double>& y, const std::string& what) {
  PreparedResponses r;
  r.n = static_cast<int>(y.size());
  if (r.n < 3) throw InputError(what + ": need at least 3 pulses, got " + std::to_string(r.n));
  for (int i = 0; i < r.n; ++i)
    if (!std::isfinite(y[i]))
      throw InputError(what + ": pulse " + std::to_string(i) + " has a non-finite response (NaN or inf)");
  r.y = y;
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  r.constant = !(*hi > *lo);

  r.order.resize(r.n);
  std::iota(r.order.begin(), r.order.end(), 0);
  std::stable_sort(r.order.begin(), r.order.end(), [&](int a, int b) { return y[a] < y[b]; });
  r.group_start.resize(r.n);
  r.n0 = static_cast<long long>(r.n) * (r.n - 1) / 2;
  for (int k = 0; k < r.n; ++k) {
    const bool tied = k > 0 && y[r.order[k]] == y[r.order[k - 1]];
    r.group_start[k] = tied ? r.group_start[k - 1] : k;
    r.n2 += k - r.group_start[k];
  }

  // Mean of y / m with m = max |y| (no overflow for |y| up to DBL_MAX), centred, then scaled.
  const double m = std::max(std::abs(*lo), std::abs(*hi));
  double mean_over_m = 0;
  for (double v : y) mean_over_m += m > 0 ? v / m : 0.0;
  mean_over_m /= r.n;
  r.centred.resize(r.n);
  double spread = 0;  // max |y - mean| / m
  for (int i = 0; i < r.n; ++i) {
    r.centred[i] = m > 0 ? y[i] / m - mean_over_m : 0.0;
    spread = std::max(spread, std::abs(r.centred[i]));
  }
  r.scale = spread > 0 ? m * spread : 1.0;
  r.mean = spread > 0 ? mean_over_m / spread : 0.0;
  for (int i = 0; i < r.n; ++i) {
    if (spread > 0) r.centred[i] /= spread;
    r.syy += r.centred[i] * r.centred[i];
  }

  r.bins = sturges_bins(r.n);
  std::vector<int> bin(r.n, 0), counts(r.bins, 0);
  if (!r.constant)
    for (int i = 0; i < r.n; ++i) bin[i] = cm_nmi_bin(y[i], *lo, *hi - *lo, r.bins);
  for (int b : bin) ++counts[b];
  r.bin_start.assign(r.bins + 1, 0);
  for (int b = 0; b < r.bins; ++b) r.bin_start[b + 1] = r.bin_start[b] + counts[b];
  r.bin_order.resize(r.n);
  std::vector<int> fill(r.bin_start.begin(), r.bin_start.end() - 1);
  for (int i = 0; i < r.n; ++i) r.bin_order[fill[bin[i]]++] = i;
  double clogc = 0;
  for (int c : counts) clogc += cm_nmi_clogc(c);
  r.hy = std::log(static_cast<double>(r.n)) - clogc / r.n;
  return r;
}

}  // namespace cm::stats
