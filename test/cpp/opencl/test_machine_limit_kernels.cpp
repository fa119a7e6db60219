// The machine-limit kernels (kernels/machine_limits.cl, used by `corticomap bench machine`) compute
// what they claim, checked element by element against the same float arithmetic on the host, so the
// timed work is the stated work. Skipped without a device.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "opencl/internal/kernel_args.h"
#include "opencl/opencl_runtime.h"

namespace {

std::vector<double> read(const cl::Buffer& b, size_t n) {
  std::vector<double> out(n);
  cm::opencl::read_floats(b, n, out.data(), "test readback");
  return out;
}

TEST(MachineLimitKernels, TriadIsBPlusSTimesC) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  const int n = 1000;
  std::vector<float> b(n), c(n);
  for (int i = 0; i < n; ++i) b[i] = 0.5f * i, c[i] = 1.0f - 0.25f * i;
  struct Args {
    cl::Buffer a, b, c;
    cl_float s;
    cl_int n;
    auto fields() const { return std::tie(a, b, c, s, n); }
  } args{cm::opencl::device_buffer<float>(n), cm::opencl::upload(b), cm::opencl::upload(c), 3.0f, n};
  cl::Kernel k = cm::opencl::kernel("machine_limits.cl", "triad");
  cm::opencl::set_args(k, args, "triad");
  cm::opencl::launch(k, n, "triad");
  const std::vector<double> a = read(args.a, n);
  for (int i = 0; i < n; ++i) ASSERT_EQ(a[i], static_cast<double>(b[i] + 3.0f * c[i])) << i;  // exact: small integers/4
}

struct PeakArgs {
  cl::Buffer out;
  cl_float x;
  cl_int iterations;
  auto fields() const { return std::tie(out, x, iterations); }
};

// Host replica of a peak kernel: per work-item 16 lanes x 6 chains, lane l's chain c starting at
// x + lane_offset[l] + 0.01 c, `iterations` steps each; lane l's output is the sum of its 6 chains.
template <class Step>
std::vector<double> host_peak(float x, int iterations, Step step) {
  const float lane_offset[16] = {0,     1e-3f, 2e-3f, 3e-3f,   4e-3f,   5e-3f,   6e-3f,   7e-3f,
                                 8e-3f, 9e-3f, 1e-2f, 1.1e-2f, 1.2e-2f, 1.3e-2f, 1.4e-2f, 1.5e-2f};
  std::vector<double> lanes(16, 0.0);
  for (int l = 0; l < 16; ++l)
    for (int c = 0; c < 6; ++c) {
      float v = (x + lane_offset[l]) + 0.01f * static_cast<float>(c);
      for (int i = 0; i < iterations; ++i) v = step(v);
      lanes[l] += v;
    }
  return lanes;
}

void expect_peak_kernel(const char* name, float x, int iterations, const std::vector<double>& lanes, double rel) {
  const int items = 64;
  PeakArgs args{cm::opencl::device_buffer<float>(16 * items), x, iterations};
  cl::Kernel k = cm::opencl::kernel("machine_limits.cl", name);
  cm::opencl::set_args(k, args, name);
  cm::opencl::launch(k, items, name);
  const std::vector<double> out = read(args.out, 16 * items);
  for (int i = 0; i < 16 * items; ++i) EXPECT_NEAR(out[i], lanes[i % 16], rel * lanes[i % 16]) << name << " " << i;
}

TEST(MachineLimitKernels, PeakChainsMatchTheHost) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  const int iterations = 7;
  // FMA: the same float arithmetic; only the order of the 6-chain sum may differ.
  expect_peak_kernel("fma_peak", 1.25f, iterations,
                     host_peak(1.25f, iterations, [](float v) { return std::fma(v, 0.9999999f, 1e-7f); }), 1e-6);
  // OpenCL allows 3 ulp for float sqrt and 2.5 ulp for division: compare in relative terms.
  expect_peak_kernel("sqrt_peak", 1.5f, iterations,
                     host_peak(1.5f, iterations, [](float v) { return std::sqrt(v) + 0.5f; }), 1e-5);
  expect_peak_kernel("div_peak", 1.5f, iterations,
                     host_peak(1.5f, iterations, [](float v) { return 2.0f / (v + 1.0f); }), 1e-5);
  expect_peak_kernel("sqrt_div_peak", 1.5f, iterations,
                     host_peak(1.5f, iterations, [](float v) { return std::sqrt(v) / (v + 1.0f) + 0.5f; }), 1e-5);
}

}  // namespace
