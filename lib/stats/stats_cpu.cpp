#include "stats/stats_cpu.h"

#include <cmath>
#include <stdexcept>

#include "stats/correlation_ratio.h"
#include "stats/kendall_tau_b.h"
#include "stats/normalized_mutual_information.h"
#include "stats/pearson.h"
#include "stats/regression.h"

namespace cm::stats {

HostMatrix vertex_major(const double* data, size_t n_vertices, size_t n_pulses) {
  return {data, n_vertices, n_pulses, static_cast<std::ptrdiff_t>(n_pulses), 1};
}

HostMatrix pulse_major(const double* data, size_t n_vertices, size_t n_pulses) {
  return {data, n_vertices, n_pulses, 1, static_cast<std::ptrdiff_t>(n_vertices)};
}

double statistic_value(Statistic s, const double* x, std::ptrdiff_t stride, const PreparedResponses& y,
                       const StatOptions& o, std::vector<double>& scratch) {
  const bool abs_value = o.kind == ResponseKind::Threshold;
  switch (s) {
    case Statistic::Kendall: {
      const double t = kendall_tau_b(x, stride, y, o.kendall, scratch);
      return abs_value ? std::fabs(t) : t;
    }
    case Statistic::Pearson: {
      const double r = pearson(x, stride, y);
      return abs_value ? std::fabs(r) : r;
    }
    case Statistic::Ratio:
      return correlation_ratio(x, stride, y);
    case Statistic::NMI:
      return normalized_mutual_information(x, stride, y);
    case Statistic::R2Linear:
    case Statistic::R2Exp:
    case Statistic::R2Sigmoid: {
      double params[4];
      return regression_value(regression_model(s), x, stride, y, params);
    }
    case Statistic::CoG:
      break;
  }
  throw std::invalid_argument("statistic_value: cog uses coil centres, not the field (see centre_of_gravity.h)");
}

std::vector<double> statistic_map_cpu(Statistic s, const PreparedResponses& y, const HostMatrix& X,
                                      const StatOptions& o) {
  if (s == Statistic::CoG)
    throw std::invalid_argument("statistic_map_cpu: cog uses coil centres, not the field (see centre_of_gravity.h)");
  if (X.n_pulses != static_cast<size_t>(y.n))
    throw std::invalid_argument("statistic_map_cpu: field matrix has " + std::to_string(X.n_pulses) +
                                " pulses, responses " + std::to_string(y.n));
  if (is_regression(s)) check_regression_pulses(regression_model(s), y.n, "responses");
  std::vector<double> out(X.n_vertices, 0.0);
  if (y.constant) return out;
  const long long nv = static_cast<long long>(X.n_vertices);
  // Small maps run on one thread: OpenMP's fork and join cost milliseconds on a loaded machine (a
  // 492-vertex x 30-pulse tau map inside a 200-resample bootstrap: 25 ms with 2 threads, 3 ms with 1).
#pragma omp parallel if (nv >= 2048)
  {
    std::vector<double> scratch;
#pragma omp for schedule(dynamic, 256)
    for (long long v = 0; v < nv; ++v)
      out[v] = statistic_value(s, X.data + v * X.vertex_stride, X.pulse_stride, y, o, scratch);
  }
  return out;
}

}  // namespace cm::stats
