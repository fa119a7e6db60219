#pragma once
// Normalised mutual information I(X,Y) / min(H(X), H(Y)) by equal-width binning, Sturges' bin
// count ([Matthaeus2008] Eqs 4.5-4.8; bin rule in kernels/stats_nmi.h and docs/statistics.md), double
// precision. x: one vertex's field values. Result in [0, 1]; 0 for constant x or constant y.
#include <cstddef>
#include <vector>

#include "stats/prepared_responses.h"

namespace cm::stats {

double normalized_mutual_information(const double* x, std::ptrdiff_t stride, const PreparedResponses& y);
double normalized_mutual_information(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cm::stats
