// OpenCL (float) maps against the double CPU reference on the same field matrix, away from exact
// ties (and, for NMI, away from bin edges, where float and double may pick different bins).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "opencl/opencl_runtime.h"
#include "stats/internal/stats_device.h"
#include "stats/stats_cpu.h"
#include "stats/stats_opencl.h"
#include "stats_fixtures.h"

namespace {

using namespace cm::stats;

struct Field {
  int V, n;
  std::vector<double> x;  // vertex-major, values exactly representable in float
};

// Smooth "field" per vertex: a random gain times a random positive profile; responses depend on
// one vertex so that the maps span [-1, 1].
Field make_field(int V, int n, std::mt19937_64& rng) {
  Field f{V, n, std::vector<double>(size_t(V) * n)};
  std::uniform_real_distribution<double> U(0.1, 2.0);
  for (double& v : f.x) v = static_cast<float>(U(rng));
  return f;
}

// Smallest relative gap between two distinct x values of vertex v, and between a value and a bin
// edge of Sturges' bins.
bool near_tie_or_edge(const Field& f, int v, double tol) {
  std::vector<double> x(f.x.begin() + size_t(v) * f.n, f.x.begin() + size_t(v + 1) * f.n);
  std::sort(x.begin(), x.end());
  for (int k = 1; k < f.n; ++k)
    if (x[k] - x[k - 1] < tol) return true;
  const int kb = sturges_bins(f.n);
  const double lo = x.front(), hi = x.back();
  for (double s : x) {
    const double t = (s - lo) / (hi - lo) * kb;
    if (s != lo && s != hi && std::fabs(t - std::round(t)) < tol * kb / (hi - lo)) return true;
  }
  return false;
}

void compare(Statistic s, const Field& f, const std::vector<double>& y, const StatOptions& o, double tol,
             bool skip_near_ties) {
  const PreparedResponses r = prepare_responses(y);
  const auto cpu = statistic_map_cpu(s, r, vertex_major(f.x.data(), f.V, f.n), o);
  const auto gpu = statistic_map_opencl(s, r, vertex_major(f.x.data(), f.V, f.n), o);
  ASSERT_EQ(cpu.size(), gpu.size());
  int compared = 0;
  double worst = 0;
  for (int v = 0; v < f.V; ++v) {
    if (skip_near_ties && near_tie_or_edge(f, v, 1e-5)) continue;
    ++compared;
    worst = std::max(worst, std::fabs(cpu[v] - gpu[v]));
    EXPECT_NEAR(gpu[v], cpu[v], tol) << statistic_name(s) << " vertex " << v << " n=" << f.n;
  }
  EXPECT_GT(compared, f.V / 2);
  ::testing::Test::RecordProperty(statistic_name(s) + "_n" + std::to_string(f.n) + "_max_abs_diff",
                                  std::to_string(worst));
}

class StatsOpenCL : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  }
};

TEST_F(StatsOpenCL, AllStatisticsAgreeWithCpu) {
  std::mt19937_64 rng(5);
  for (int n : {3, 12, 34, 130}) {
    const Field f = make_field(n >= 100 ? 300 : 1000, n, rng);
    std::vector<double> y(f.x.begin() + 17 * n, f.x.begin() + 18 * n);  // vertex 17 is the "hotspot"
    for (double& v : y) v = std::exp(2 * v) + 0.5;
    for (ResponseKind kind : {ResponseKind::Amplitude, ResponseKind::Threshold}) {
      StatOptions o;
      o.kind = kind;
      for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge}) {
        o.kendall = m;
        compare(Statistic::Kendall, f, y, o, 1e-5, false);  // tau only compares: exact in float
      }
      o.kendall = KendallMethod::Auto;
      compare(Statistic::Pearson, f, y, o, 1e-5, false);
      compare(Statistic::Ratio, f, y, o, 1e-5, false);
      compare(Statistic::NMI, f, y, o, 1e-5, true);
    }
  }
}

TEST_F(StatsOpenCL, TiesInResponsesAndConstantCases) {
  std::mt19937_64 rng(9);
  Field f = make_field(500, 40, rng);
  for (int i = 0; i < f.n; ++i) f.x[size_t(3) * f.n + i] = 1.25;  // vertex 3: constant field
  std::vector<double> y = test_stats::sample(f.n, rng, 4);        // four levels: many ties
  for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge}) {
    StatOptions o;
    o.kendall = m;
    compare(Statistic::Kendall, f, y, o, 1e-5, false);
    const auto gpu =
        statistic_map_opencl(Statistic::Kendall, prepare_responses(y), vertex_major(f.x.data(), f.V, f.n), o);
    EXPECT_EQ(gpu[3], 0.0);
  }
  for (Statistic s : {Statistic::Pearson, Statistic::Ratio, Statistic::NMI}) {
    const auto gpu = statistic_map_opencl(s, prepare_responses(y), vertex_major(f.x.data(), f.V, f.n));
    EXPECT_EQ(gpu[3], 0.0) << statistic_name(s);
  }
  // n > CM_KENDALL_SORT_MAX_N: Merge runs the per-vertex merge kernel on global scratch, Pairs too.
  Field big = make_field(100, 1030, rng);
  const std::vector<double> yb = test_stats::sample(big.n, rng, 6);
  for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge}) {
    StatOptions o;
    o.kendall = m;
    compare(Statistic::Kendall, big, yb, o, 1e-5, false);
  }
  const auto zero = statistic_map_opencl(Statistic::Pearson, prepare_responses(std::vector<double>(f.n, 2.0)),
                                         vertex_major(f.x.data(), f.V, f.n));
  EXPECT_TRUE(std::all_of(zero.begin(), zero.end(), [](double v) { return v == 0.0; }));
}

// The lane pair kernel counts a pair with two compares when no lane of its 16 vertices holds a NaN, and
// with three otherwise (kernels/stats_kendall_lanes.h): both give the CPU pair counts, with ties in x
// and y, a NaN in some vertices (neither less, greater nor equal: not a tie) and none in others.
TEST_F(StatsOpenCL, PairCountsWithTiesAndNaNEqualTheCpu) {
  std::mt19937_64 rng(11);
  const int V = 96, n = 34;
  Field f{V, n, std::vector<double>(size_t(V) * n)};
  std::uniform_int_distribution<int> level(0, 5);
  for (double& v : f.x) v = 0.5 * level(rng);                      // six levels: many ties in x
  for (int v : {1, 20, 21, 70}) f.x[size_t(v) * n + v % n] = NAN;  // work-items 0, 1 and 4; 2, 3, 5 have none
  f.x[size_t(40) * n + 3] = f.x[size_t(40) * n + 9] = NAN;
  const std::vector<double> y = test_stats::sample(n, rng, 5);  // ties in y
  for (ResponseKind kind : {ResponseKind::Amplitude, ResponseKind::Threshold}) {
    StatOptions o;
    o.kind = kind;
    o.kendall = KendallMethod::Pairs;
    const PreparedResponses r = prepare_responses(y);
    const auto cpu = statistic_map_cpu(Statistic::Kendall, r, vertex_major(f.x.data(), V, n), o);
    const auto gpu = statistic_map_opencl(Statistic::Kendall, r, vertex_major(f.x.data(), V, n), o);
    int nonzero = 0;
    for (int v = 0; v < V; ++v) {
      EXPECT_NEAR(gpu[v], cpu[v], 1e-6) << "vertex " << v;
      nonzero += cpu[v] != 0;
    }
    EXPECT_GT(nonzero, V / 2);
  }
}

// The chunk interface writes at an offset inside a larger output buffer and leaves the rest alone.
TEST_F(StatsOpenCL, DeviceChunkWithOffset) {
  std::mt19937_64 rng(2);
  const Field f = make_field(100, 20, rng);
  std::vector<float> xt(f.x.size());
  for (int i = 0; i < f.n; ++i)
    for (int v = 0; v < f.V; ++v) xt[size_t(i) * f.V + v] = static_cast<float>(f.x[size_t(v) * f.n + i]);
  std::vector<double> y = test_stats::sample(f.n, rng);
  const PreparedResponses r = prepare_responses(y);
  auto& rt = cm::opencl::runtime();
  cl::Buffer bx(rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(float) * xt.size(), xt.data());
  std::vector<float> init(f.V + 50, -7.0f);
  cl::Buffer out(rt.context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof(float) * init.size(), init.data());
  const DeviceResponses d = upload_responses(r);
  statistic_map_opencl(Statistic::Kendall, d, bx, f.V, out, 25);
  std::vector<float> got(init.size());
  rt.queue.enqueueReadBuffer(out, CL_TRUE, 0, sizeof(float) * got.size(), got.data());
  const auto cpu = statistic_map_cpu(Statistic::Kendall, r, vertex_major(f.x.data(), f.V, f.n));
  for (int k = 0; k < 25; ++k) EXPECT_EQ(got[k], -7.0f);
  for (int v = 0; v < f.V; ++v) EXPECT_NEAR(got[25 + v], cpu[v], 1e-6);
  for (size_t k = 25 + f.V; k < got.size(); ++k) EXPECT_EQ(got[k], -7.0f);
}

}  // namespace

namespace {

// One response of 1e20 among values near 1 (issue 10, class 5): in float, y - mean(y) squared
// overflows unless the responses are centred and scaled in double first. Pearson is exactly the
// long-double reference; the maps are not 0 / NaN everywhere.
TEST_F(StatsOpenCL, ExtremeResponseIsScaledBeforeTheFloatKernels) {
  std::mt19937_64 rng(3);
  const Field f = make_field(200, 30, rng);
  std::vector<double> y(f.x.begin() + 5 * f.n, f.x.begin() + 6 * f.n);
  y[7] = 1e20;
  const PreparedResponses r = prepare_responses(y);
  for (Statistic s : {Statistic::Pearson, Statistic::Ratio}) {
    const auto cpu = statistic_map_cpu(s, r, vertex_major(f.x.data(), f.V, f.n));
    const auto gpu = statistic_map_opencl(s, r, vertex_major(f.x.data(), f.V, f.n));
    int nonzero = 0;
    for (int v = 0; v < f.V; ++v) {
      ASSERT_TRUE(std::isfinite(gpu[v])) << statistic_name(s) << " vertex " << v;
      EXPECT_NEAR(gpu[v], cpu[v], 1e-5) << statistic_name(s) << " vertex " << v;
      nonzero += gpu[v] != 0;
    }
    EXPECT_GT(nonzero, f.V / 2) << statistic_name(s);
  }
}

}  // namespace
