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

TEST(MachineLimitKernels, FmaChainsAndSqrtDivisionChainsMatchTheHost) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  const int items = 64, iterations = 7;
  PeakArgs args{cm::opencl::device_buffer<float>(items), 1.25f, iterations};
  cl::Kernel fma = cm::opencl::kernel("machine_limits.cl", "fma_peak");
  cm::opencl::set_args(fma, args, "fma_peak");
  cm::opencl::launch(fma, items, "fma_peak");
  // Host: 16 chains v_k = fma(v_k, m, c) from x + k * 1e-3 (the kernel's start values), summed.
  const float starts[16] = {0,     1e-3f, 2e-3f, 3e-3f,   4e-3f,   5e-3f,   6e-3f,   7e-3f,
                            8e-3f, 9e-3f, 1e-2f, 1.1e-2f, 1.2e-2f, 1.3e-2f, 1.4e-2f, 1.5e-2f};
  double expected = 0;
  for (float s : starts) {
    float v = 1.25f + s;
    for (int i = 0; i < iterations; ++i) v = std::fma(v, 0.9999999f, 1e-7f);
    expected += v;
  }
  for (double v : read(args.out, items)) EXPECT_NEAR(v, expected, 1e-5 * expected);  // sum order may differ
  cl::Kernel sd = cm::opencl::kernel("machine_limits.cl", "sqrt_div_peak");
  cm::opencl::set_args(sd, args, "sqrt_div_peak");
  cm::opencl::launch(sd, items, "sqrt_div_peak");
  double expected_sd = 0;
  for (float s : {0.0f, 0.1f, 0.2f, 0.3f}) {
    double v = 1.25 + s;
    for (int i = 0; i < iterations; ++i) v = std::sqrt(v) / (v + 1.0) + 0.5;
    expected_sd += v;
  }
  // OpenCL allows 3 ulp for float sqrt and 2.5 ulp for division: compare in relative terms.
  for (double v : read(args.out, items)) EXPECT_NEAR(v, expected_sd, 1e-5 * expected_sd);
}

}  // namespace
