#pragma once
// One muscle's responses y (n pulses), checked and preprocessed once for all vertices: the
// per-muscle constants every per-vertex statistic in kernels/stats_*.h takes.
#include <string>
#include <vector>

namespace cm::stats {

struct PreparedResponses {
  int n = 0;
  // All y equal: every statistic's map is zeros; the caller reports a warning (never NaN).
  bool constant = false;
  std::vector<double> y;  // as given, pulse order
  // Kendall tau-b: pulses sorted by y (stable), per sorted index the first sorted index with the
  // same y, and the pairs tied in y (n2) among n0 = n(n-1)/2.
  std::vector<int> order, group_start;
  long long n0 = 0, n2 = 0;
  // Pearson and correlation ratio, scale-safe for the float kernels: with s = scale =
  // max |y - mean(y)| (computed in double), mean = mean(y) / s, centred = (y - mean(y)) / s (pulse
  // order, within [-1, 1]) and syy = sum centred^2 (<= n). Both statistics are invariant to this
  // scaling, so one response of 1e20 among values near 1 (or 1e-30 responses) neither overflows nor
  // underflows in float.
  double mean = 0, syy = 0, scale = 1;
  std::vector<double> centred;
  // NMI: Sturges' bin count (same for x), pulses grouped by y bin, group offsets (bins + 1), H(Y).
  int bins = 0;
  std::vector<int> bin_order, bin_start;
  double hy = 0;
};

// Throws cm::InputError naming `what` and the pulse (row) when n < 3 or a response is not finite.
PreparedResponses prepare_responses(const std::vector<double>& y, const std::string& what = "responses");

// Sturges' rule, ceil(log2 n) + 1 (numpy's 'sturges'), used for both x and y in NMI.
int sturges_bins(int n);

}  // namespace cm::stats
