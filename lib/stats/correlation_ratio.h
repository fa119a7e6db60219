#pragma once
// Correlation ratio eta(Y|X) by [Matthaeus2008]'s hybrid Parzen formula (Eq. 4.14, appendix A.3) with
// Gaussian windows of sigma = 10 (x_max - x_min) / n (§4.5.3), double precision; formula in
// kernels/stats_ratio.h (shared with OpenCL). x: one vertex's field values. Result near [0, 1]
// (1: y a function of x, 0: independent); 0 for constant x or constant y. O(n^2).
#include <cstddef>
#include <vector>

#include "stats/prepared_responses.h"

namespace cm::stats {

double correlation_ratio(const double* x, std::ptrdiff_t stride, const PreparedResponses& y);
double correlation_ratio(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cm::stats
