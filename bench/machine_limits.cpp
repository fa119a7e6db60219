#include "bench/machine_limits.h"

#include <algorithm>
#include <chrono>
#include <vector>

#include "opencl/internal/kernel_args.h"
#include "opencl/internal/runtime.h"

namespace cm::bench {
namespace {

// Seconds of the best of `repeats` runs of `launch` (each ends with queue.finish()).
template <class F>
double best_seconds(int repeats, F&& launch) {
  launch();  // warm-up: builds the program, touches the buffers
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
  opencl::Runtime& rt = opencl::runtime();
  MachineLimits m;
  m.device = rt.device_name;
  const std::string file = "machine_limits.cl";

  // Triad over 16 Mi floats per array (64 MB each, far beyond any cache).
  const int n = 1 << 24;
  const std::vector<float> ones(n, 1.0f);
  TriadArgs t{opencl::device_buffer<float>(n), opencl::upload(ones), opencl::upload(ones), 0.5f, n};
  cl::Kernel triad = opencl::kernel(file, "triad");
  opencl::set_args(triad, t, "triad");
  const double triad_s = best_seconds(repeats, [&] {
    opencl::launch(triad, n, "triad");
    opencl::check(rt.queue.finish(), "triad");
  });
  m.triad_gb_s = 12.0 * n / triad_s / 1e9;

  // Enough work-items for every lane of every core, enough iterations to dwarf the launch.
  const int items = 1 << 16;
  cl::Buffer out = opencl::device_buffer<float>(items);
  const int fma_iterations = 1024;
  cl::Kernel fma = opencl::kernel(file, "fma_peak");
  opencl::set_args(fma, PeakArgs{out, 1.0f, fma_iterations}, "fma_peak");
  const double fma_s = best_seconds(repeats, [&] {
    opencl::launch(fma, items, "fma_peak");
    opencl::check(rt.queue.finish(), "fma_peak");
  });
  m.fma_gflop_s = 32.0 * fma_iterations * items / fma_s / 1e9;

  const int sd_iterations = 256;
  cl::Kernel sd = opencl::kernel(file, "sqrt_div_peak");
  opencl::set_args(sd, PeakArgs{out, 1.5f, sd_iterations}, "sqrt_div_peak");
  const double sd_s = best_seconds(repeats, [&] {
    opencl::launch(sd, items, "sqrt_div_peak");
    opencl::check(rt.queue.finish(), "sqrt_div_peak");
  });
  m.sqrt_div_per_s = 4.0 * sd_iterations * items / sd_s;
  return m;
}

}  // namespace cm::bench
