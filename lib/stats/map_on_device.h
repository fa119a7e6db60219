#pragma once
// One statistic's map, or one regression fit, over a host field matrix on the device asked for: the CPU
// reference (double, stats_cpu.h, regression_map_cpu) or OpenCL (float, stats_opencl.h,
// regression_map_opencl), as field::resolve_device picks for `device` (corticomap.stats; the mapping
// engine keeps its chunks on the device instead, mapping/internal/field_matrix_source.h).
#include <cstddef>
#include <string>
#include <vector>

#include "field/field_request.h"
#include "stats/prepared_responses.h"
#include "stats/regression.h"
#include "stats/statistic.h"
#include "stats/stats_cpu.h"

namespace cm::stats {

// vertex_major(data, n_vertices, n_pulses) of a field matrix given as numpy holds it ((n_vertices, n_pulses),
// C order), after checking it: cm::InputError naming `what` when n_pulses differs from n_responses (one column per
// response) or an entry is not finite (naming its row and column).
HostMatrix checked_vertex_major(const double* data, size_t n_vertices, size_t n_pulses, size_t n_responses,
                                const std::string& what);

// statistic_map_cpu or statistic_map_opencl: one value per vertex, zeros when y.constant (the caller warns).
std::vector<double> statistic_map_on(Statistic s, const PreparedResponses& y, const HostMatrix& X, const StatOptions& o,
                                     field::Device device);

// regression_map_cpu or regression_map_opencl.
RegressionMap regression_map_on(RegressionModel m, const PreparedResponses& y, const HostMatrix& X,
                                field::Device device);

}  // namespace cm::stats
