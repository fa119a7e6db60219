// stats/map_on_device.h: the checked numpy-layout view (errors name X, the row and the column) and the device
// dispatch: the CPU path is the CPU reference exactly, the OpenCL path (where a device exists) the float kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "opencl/opencl_runtime.h"
#include "stats/map_on_device.h"
#include "stats_fixtures.h"
#include "support/input_error.h"

namespace cm::stats {
namespace {

TEST(MapOnDevice, CheckedViewRefusesAWrongPulseCountAndNonFiniteValues) {
  std::vector<double> x(4 * 5, 1.0);
  const HostMatrix m = checked_vertex_major(x.data(), 4, 5, 5, "X");
  EXPECT_EQ(m.vertex_stride, 5);
  EXPECT_EQ(m.pulse_stride, 1);
  test::expect_input_error([&] { checked_vertex_major(x.data(), 4, 5, 6, "X"); },
                           {"X has 5 pulses (columns)", "6 responses"});
  x[1 * 5 + 2] = std::numeric_limits<double>::quiet_NaN();
  test::expect_input_error([&] { checked_vertex_major(x.data(), 4, 5, 5, "X"); }, {"X row 1, column 2 is nan"});
}

TEST(MapOnDevice, EachDeviceRunsItsBackEnd) {
  const int V = 40, n = 17;
  std::mt19937_64 rng(5);
  std::vector<double> x(size_t(V) * n);
  for (double& v : x) v = static_cast<float>(std::uniform_real_distribution<double>(0.1, 2.0)(rng));
  std::vector<double> first(x.begin(), x.begin() + n);
  const PreparedResponses y = prepare_responses(test_stats::noisy_response(first, 0.1, rng));
  const HostMatrix X = vertex_major(x.data(), V, n);
  EXPECT_EQ(statistic_map_on(Statistic::Pearson, y, X, {}, field::Device::Cpu),
            statistic_map_cpu(Statistic::Pearson, y, X));
  EXPECT_EQ(regression_map_on(RegressionModel::Linear, y, X, field::Device::Cpu).r2,
            regression_map_cpu(RegressionModel::Linear, y, X).r2);
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  const auto cpu = statistic_map_cpu(Statistic::Pearson, y, X),
             cl = statistic_map_on(Statistic::Pearson, y, X, {}, field::Device::OpenCL);
  bool any_difference = false;
  for (int v = 0; v < V; ++v) {
    EXPECT_NEAR(cl[size_t(v)], cpu[size_t(v)], 1e-5) << v;
    any_difference |= cl[size_t(v)] != cpu[size_t(v)];
  }
  EXPECT_TRUE(any_difference);  // float kernels, not the double reference
}

}  // namespace
}  // namespace cm::stats
