#pragma once
// Pearson's correlation coefficient rho ([Matthaeus2008] Eq. 4.4), double precision; formula in
// kernels/stats_pearson.h (shared with OpenCL). x: one vertex's field values; result in [-1, 1],
// 0 for constant x or constant y.
#include <cstddef>
#include <vector>

#include "stats/prepared_responses.h"

namespace cm::stats {

double pearson(const double* x, std::ptrdiff_t stride, const PreparedResponses& y);
double pearson(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cm::stats
