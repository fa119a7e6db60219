#include "stats/stats_opencl.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "opencl/internal/kernel_args.h"
#include "stats/internal/stats_device.h"
#include "stats/kendall_tau_b.h"
#include "stats/regression.h"
#include "stats_kendall.h"

namespace cm::stats {
namespace {

// Per-work-item scratch of the merge kernel is bounded by launching at most this many bytes' worth
// of work-items at once.
constexpr size_t kMergeScratchBytes = size_t(64) << 20;
// Vertices per work-item of the Kendall pair kernel and the correlation-ratio kernel.
constexpr size_t kLanes = CM_KENDALL_LANES;

// The arguments of the kernels of kernels/stats_map.cl, in their parameter order.
struct KendallLanesArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer order, group_start;
  cl_int n;
  cl_long n2;
  cl_int take_abs;
  cl::Buffer out;
  cl_int out_offset;
  auto fields() const { return std::tie(X, V, order, group_start, n, n2, take_abs, out, out_offset); }
};
struct KendallMergeArgs {
  cl::Buffer X;
  cl_int V, v0;
  cl::Buffer order, group_start;
  cl_int n;
  cl_long n2;
  cl_int take_abs;
  cl::Buffer scratch, out;
  cl_int out_offset;
  auto fields() const { return std::tie(X, V, v0, order, group_start, n, n2, take_abs, scratch, out, out_offset); }
};
struct PearsonArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer yc;
  cl_float syy;
  cl_int n, take_abs;
  cl::Buffer out;
  cl_int out_offset;
  auto fields() const { return std::tie(X, V, yc, syy, n, take_abs, out, out_offset); }
};
struct RatioArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer yc;
  cl_float ymean, syy;
  cl_int n;
  cl::Buffer out;
  cl_int out_offset;
  auto fields() const { return std::tie(X, V, yc, ymean, syy, n, out, out_offset); }
};
struct NmiArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer bin_order, bin_start;
  cl_int ky, kx;
  cl_float hy;
  cl_int n;
  cl::Buffer out;
  cl_int out_offset;
  auto fields() const { return std::tie(X, V, bin_order, bin_start, ky, kx, hy, n, out, out_offset); }
};

struct KendallPermutedArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer orders, group_start;
  cl_int n;
  cl_long n2;
  cl_int take_abs, P;
  cl::Buffer maxima;
  auto fields() const { return std::tie(X, V, orders, group_start, n, n2, take_abs, P, maxima); }
};

// The float of an order-preserving int (kendall_ordered_int of kernels/stats_map.cl).
float from_ordered_int(cl_int i) {
  const cl_int bits = i >= 0 ? i : (i ^ 0x7FFFFFFF);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

}  // namespace

bool permutation_maxima_opencl(Statistic s, const DeviceResponses& y, const std::vector<int>& orders, size_t count,
                               const cl::Buffer& X, size_t n_vertices, const StatOptions& o, double* maxima) {
  if (s != Statistic::Kendall || y.n > CM_KENDALL_PERMUTED_MAX_N ||
      resolve_kendall_method(o.kendall, y.n, true) != KendallMethod::Pairs)
    return false;
  if (orders.size() != count * static_cast<size_t>(y.n))
    throw std::invalid_argument("permutation_maxima_opencl: orders hold " + std::to_string(orders.size()) +
                                " entries, expected " + std::to_string(count) + " x " + std::to_string(y.n));
  if (count == 0 || n_vertices == 0) return true;
  if (y.constant) {
    std::fill(maxima, maxima + count, 0.0);
    return true;
  }
  const cl::Buffer bmax = opencl::upload(std::vector<cl_int>(count, std::numeric_limits<cl_int>::min()));
  const cl_int take_abs = o.kind == ResponseKind::Threshold ? 1 : 0;
  opencl::run("stats_map.cl", "stats_kendall_pairs_permuted_max",
              KendallPermutedArgs{X, static_cast<cl_int>(n_vertices), opencl::upload(orders), y.group_start, y.n, y.n2,
                                  take_abs, static_cast<cl_int>(count), bmax},
              (n_vertices + kLanes - 1) / kLanes);
  std::vector<cl_int> m(count);
  opencl::check(opencl::runtime().queue.enqueueReadBuffer(bmax, CL_TRUE, 0, sizeof(cl_int) * count, m.data()),
                "reading the permutation maxima");
  for (size_t q = 0; q < count; ++q) maxima[q] = from_ordered_int(m[q]);
  return true;
}

DeviceResponses upload_responses(const PreparedResponses& y) {
  DeviceResponses d;
  d.n = y.n;
  d.constant = y.constant;
  d.order = opencl::upload(y.order);
  d.group_start = opencl::upload(y.group_start);
  d.centred = opencl::upload(std::vector<float>(y.centred.begin(), y.centred.end()));
  d.bin_order = opencl::upload(y.bin_order);
  d.bin_start = opencl::upload(y.bin_start);
  d.n2 = y.n2;
  d.mean = static_cast<float>(y.mean);
  d.syy = static_cast<float>(y.syy);
  d.hy = static_cast<float>(y.hy);
  d.bins = y.bins;
  d.ymean = static_cast<float>(y.mean * y.scale);
  d.yscale = static_cast<float>(y.scale);
  if (!y.centred.empty()) {
    const auto [lo, hi] = std::minmax_element(y.centred.begin(), y.centred.end());
    d.tmin = static_cast<float>(*lo);
    d.tmax = static_cast<float>(*hi);
  }
  return d;
}

void statistic_map_opencl(Statistic s, const DeviceResponses& y, const cl::Buffer& X, size_t n_vertices,
                          const cl::Buffer& out, size_t out_offset, const StatOptions& o) {
  if (s == Statistic::CoG)
    throw std::invalid_argument("statistic_map_opencl: cog uses coil centres, not the field (see centre_of_gravity.h)");
  if (is_regression(s)) check_regression_pulses(regression_model(s), y.n, "responses");
  if (n_vertices == 0) return;
  if (is_regression(s)) {
    // The map only: the parameters go to a scratch buffer (the mapping engine asks for them).
    const size_t np = regression_parameter_names(regression_model(s)).size();
    const cl::Buffer params = opencl::device_buffer<float>(n_vertices * np);
    regression_map_opencl(regression_model(s), y, X, n_vertices, out, out_offset, params);
    opencl::check(opencl::runtime().queue.finish(), "regression map");
    return;
  }
  auto& rt = opencl::runtime();
  if (y.constant) {
    opencl::check(rt.queue.enqueueFillBuffer(out, 0.0f, sizeof(float) * out_offset, sizeof(float) * n_vertices),
                  "zero map");
    return;
  }
  const cl_int V = static_cast<cl_int>(n_vertices), off = static_cast<cl_int>(out_offset);
  const cl_int take_abs = o.kind == ResponseKind::Threshold ? 1 : 0;
  const std::string file = "stats_map.cl";
  switch (s) {
    case Statistic::Kendall: {
      if (resolve_kendall_method(o.kendall, y.n, true) == KendallMethod::Pairs) {
        opencl::run(file, "stats_kendall_pairs",
                    KendallLanesArgs{X, V, y.order, y.group_start, y.n, y.n2, take_abs, out, off},
                    (n_vertices + kLanes - 1) / kLanes);
        return;
      }
      if (y.n <= CM_KENDALL_SORT_MAX_N) {
        opencl::run(file, "stats_kendall_sort",
                    KendallLanesArgs{X, V, y.order, y.group_start, y.n, y.n2, take_abs, out, off},
                    (n_vertices + CM_KENDALL_SORT_LANES - 1) / CM_KENDALL_SORT_LANES);
        return;
      }
      cl::Kernel k = opencl::kernel(file, "stats_kendall_merge");
      const size_t local = opencl::local_size(k);
      const size_t per_item = sizeof(float) * 2 * static_cast<size_t>(y.n);
      const size_t batch =
          std::min(opencl::round_up(n_vertices, local), std::max(local, kMergeScratchBytes / per_item / local * local));
      const cl::Buffer scratch = opencl::device_buffer<float>(2 * static_cast<size_t>(y.n) * batch);
      for (size_t v0 = 0; v0 < n_vertices; v0 += batch) {
        opencl::set_args(k,
                         KendallMergeArgs{X, V, static_cast<cl_int>(v0), y.order, y.group_start, y.n, y.n2, take_abs,
                                          scratch, out, off},
                         "stats_kendall_merge");
        opencl::launch(k, batch, "stats_kendall_merge");
      }
      opencl::check(rt.queue.finish(), "stats_kendall_merge");
      return;
    }
    case Statistic::Pearson:
      opencl::run(file, "stats_pearson", PearsonArgs{X, V, y.centred, y.syy, y.n, take_abs, out, off}, n_vertices);
      return;
    case Statistic::Ratio:
      opencl::run(file, "stats_ratio", RatioArgs{X, V, y.centred, y.mean, y.syy, y.n, out, off},
                  (n_vertices + kLanes - 1) / kLanes);
      return;
    case Statistic::NMI:
      opencl::run(file, "stats_nmi", NmiArgs{X, V, y.bin_order, y.bin_start, y.bins, y.bins, y.hy, y.n, out, off},
                  n_vertices);
      return;
    default:
      break;
  }
}

std::vector<double> statistic_map_opencl(Statistic s, const PreparedResponses& y, const HostMatrix& X,
                                         const StatOptions& o) {
  if (X.n_pulses != static_cast<size_t>(y.n))
    throw std::invalid_argument("statistic_map_opencl: field matrix has " + std::to_string(X.n_pulses) +
                                " pulses, responses " + std::to_string(y.n));
  const size_t V = X.n_vertices, n = X.n_pulses;
  std::vector<double> result(V, 0.0);
  if (V == 0) return result;
  std::vector<float> xf(V * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t v = 0; v < V; ++v) xf[i * V + v] = static_cast<float>(X.data[v * X.vertex_stride + i * X.pulse_stride]);
  const cl::Buffer bx = opencl::upload(xf), bout = opencl::device_buffer<float>(V, CL_MEM_WRITE_ONLY);
  statistic_map_opencl(s, upload_responses(y), bx, V, bout, 0, o);
  opencl::read_floats(bout, V, result.data(), "reading the map");
  return result;
}

}  // namespace cm::stats
