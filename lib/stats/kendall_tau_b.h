#pragma once
// Kendall's tau-b with ties ([Matthaeus2008] §4.3.1): tau_b = (n_c - n_d) / sqrt((n0 - n1)(n0 - n2)), double
// precision; formulas in kernels/stats_kendall.h (shared with the OpenCL kernels).
// x: one vertex's field values, any unit; y: responses. Result in [-1, 1]; 0 for constant x.
#include <cstddef>
#include <vector>

#include "stats/prepared_responses.h"
#include "stats/statistic.h"

namespace cm::stats {

// Pulse counts from which Auto uses the O(n log n) merge sort, measured on this machine
// (docs/statistics.md): below them the O(n^2) pair loop is faster.
constexpr int kKendallMergeFromCpu = 40;
constexpr int kKendallMergeFromOpenCL = 200;

// The OpenCL pair kernel keeps a vertex's values in private memory (kernels/stats_map.cl); above
// this many pulses OpenCL always uses the merge (CM_KENDALL_PAIRS_MAX_N of kernels/stats_kendall.h).
extern const int kKendallPairsMaxNOpenCL;

KendallMethod resolve_kendall_method(KendallMethod m, int n, bool opencl);

// x[k * stride], k = 0..n-1, against prepared y; scratch is resized to 2n when the merge is used.
double kendall_tau_b(const double* x, std::ptrdiff_t stride, const PreparedResponses& y, KendallMethod m,
                     std::vector<double>& scratch);

// Convenience for one pair of samples (prepares y each call). Throws cm::InputError on size mismatch.
double kendall_tau_b(const std::vector<double>& x, const std::vector<double>& y, KendallMethod m = KendallMethod::Auto);

}  // namespace cm::stats
