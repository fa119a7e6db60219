#include "stats/map_on_device.h"

#include "core/input_error.h"
#include "core/validate.h"
#include "stats/stats_opencl.h"

namespace cm::stats {
namespace {
bool on_opencl(field::Device device) { return field::resolve_device(device) == field::Device::OpenCL; }
}  // namespace

HostMatrix checked_vertex_major(const double* data, size_t n_vertices, size_t n_pulses, size_t n_responses,
                                const std::string& what) {
  if (n_pulses != n_responses)
    throw InputError(what + " has " + std::to_string(n_pulses) + " pulses (columns) but y has " +
                     std::to_string(n_responses) + " responses");
  require_finite(data, n_vertices, n_pulses, what);
  return vertex_major(data, n_vertices, n_pulses);
}

std::vector<double> statistic_map_on(Statistic s, const PreparedResponses& y, const HostMatrix& X, const StatOptions& o,
                                     field::Device device) {
  return on_opencl(device) ? statistic_map_opencl(s, y, X, o) : statistic_map_cpu(s, y, X, o);
}

RegressionMap regression_map_on(RegressionModel m, const PreparedResponses& y, const HostMatrix& X,
                                field::Device device) {
  return on_opencl(device) ? regression_map_opencl(m, y, X) : regression_map_cpu(m, y, X);
}

}  // namespace cm::stats
