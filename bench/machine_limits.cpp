#include "bench/machine_limits.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "opencl/internal/kernel_args.h"
#include "opencl/internal/runtime.h"

namespace cm::bench {
namespace {

// Seconds of the best of `repeats` launches of kernel `name` of machine_limits.cl over `items`
// work-items (each waited for), after one warm-up launch that builds the program and touches the buffers.
template <class Args>
double best_launch_seconds(const std::string& name, const Args& args, size_t items, int repeats) {
  cl::Kernel k = opencl::kernel("machine_limits.cl", name);
  opencl::set_args(k, args, name);
  auto launch = [&] {
    opencl::launch(k, items, name);
    opencl::check(opencl::runtime().queue.finish(), name);
  };
  launch();
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    launch();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

struct TriadArgs {
  cl::Buffer a, b, c;
  cl_float s;
  cl_int n;
  auto fields() const { return std::tie(a, b, c, s, n); }
};

struct PeakArgs {
  cl::Buffer out;
  cl_float x;
  cl_int iterations;
  auto fields() const { return std::tie(out, x, iterations); }
};

}  // namespace

MachineLimits measure_machine_limits(int repeats) {
  MachineLimits m;
  m.device = opencl::runtime().device_name;

  // Triad over 16 Mi floats per array (64 MB each, far beyond any cache).
  const int n = 1 << 24;
  const std::vector<float> ones(n, 1.0f);
  const TriadArgs triad{opencl::device_buffer<float>(n), opencl::upload(ones), opencl::upload(ones), 0.5f, n};
  m.triad_gb_s = 12.0 * n / best_launch_seconds("triad", triad, n, repeats) / 1e9;

  // Enough work-items for every lane of every core, enough iterations to dwarf the launch; each
  // work-item runs 6 float16 chains (kernels/machine_limits.cl: 96 operations per iteration).
  const int items = 1 << 14;
  const double per_iteration = 6.0 * 16.0 * items;
  cl::Buffer out = opencl::device_buffer<float>(16 * items);
  auto rate = [&](const std::string& kernel, float x, int iterations) {
    return per_iteration * iterations / best_launch_seconds(kernel, PeakArgs{out, x, iterations}, items, repeats);
  };
  m.fma_gflop_s = 2.0 * rate("fma_peak", 1.0f, 4096) / 1e9;
  m.sqrt_per_s = rate("sqrt_peak", 1.5f, 256);
  m.div_per_s = rate("div_peak", 1.5f, 256);
  m.sqrt_div_per_s = rate("sqrt_div_peak", 1.5f, 256);
  return m;
}

MachineLimits best_of(const MachineLimits& a, const MachineLimits& b) {
  MachineLimits m = a;
  m.triad_gb_s = std::max(a.triad_gb_s, b.triad_gb_s);
  m.fma_gflop_s = std::max(a.fma_gflop_s, b.fma_gflop_s);
  m.sqrt_per_s = std::max(a.sqrt_per_s, b.sqrt_per_s);
  m.div_per_s = std::max(a.div_per_s, b.div_per_s);
  m.sqrt_div_per_s = std::max(a.sqrt_div_per_s, b.sqrt_div_per_s);
  return m;
}

}  // namespace cm::bench
