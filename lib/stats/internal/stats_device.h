#pragma once
// Internal: maps of one statistic over a device-resident field chunk (the mapping engine keeps the
// chunk on the device). X: V vertices x n pulses, PULSE-MAJOR floats, X[i * V + v].
#include <cstddef>

#include "opencl/internal/runtime.h"
#include "stats/prepared_responses.h"
#include "stats/statistic.h"
#include "stats/stats_cpu.h"

namespace cm::stats {

// One muscle's preprocessed responses on the device (upload once, use for every chunk).
struct DeviceResponses {
  cl_int n = 0;
  bool constant = false;
  cl::Buffer order, group_start, centred, bin_order, bin_start;
  cl_long n2 = 0;
  cl_float mean = 0, syy = 0, hy = 0;
  cl_int bins = 0;
  // Regression (kernels/stats_regression.h): mean(y), the scale s, the range of centred.
  cl_float ymean = 0, yscale = 1, tmin = 0, tmax = 0;
};

DeviceResponses upload_responses(const PreparedResponses& y);

// Enqueues the map of `s` over X into out[out_offset .. out_offset + n_vertices) (floats); zeros
// when y.constant. Returns once enqueued (in-order queue: a later read of `out` sees the values);
// the Kendall merge path waits for its scratch. Threshold kind maps |tau|, |rho|. Throws
// std::invalid_argument for CoG.
void statistic_map_opencl(Statistic s, const DeviceResponses& y, const cl::Buffer& X, size_t n_vertices,
                          const cl::Buffer& out, size_t out_offset = 0, const StatOptions& o = {});

// The permutation test's null maxima (lib/mapping/map_uncertainty.h) in one launch, where a batched
// kernel exists: Kendall by pairs (resolve_kendall_method) with n <= CM_KENDALL_PERMUTED_MAX_N.
// orders: count x n, permutation q's sort order of the permuted responses (PreparedResponses::order;
// group_start and n2 are y's). maxima[q] = max over the n_vertices of that map. Returns false, doing
// nothing, when no batched kernel applies (the caller maps each permutation).
bool permutation_maxima_opencl(Statistic s, const DeviceResponses& y, const std::vector<int>& orders, size_t count,
                               const cl::Buffer& X, size_t n_vertices, const StatOptions& o, double* maxima);

// Regression map (stats/regression.h) over X: R^2 into out[out_offset + v], the parameters in
// original units into params[k * n_vertices + v] (k < number of parameters). Only enqueues.
enum class RegressionModel;
void regression_map_opencl(RegressionModel m, const DeviceResponses& y, const cl::Buffer& X, size_t n_vertices,
                           const cl::Buffer& out, size_t out_offset, const cl::Buffer& params);

}  // namespace cm::stats
