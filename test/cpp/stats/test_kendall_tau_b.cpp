// Kendall tau-b: O(n^2) pair loop and O(n log n) merge sort against a brute force of the
// definition ([Matthaeus2008] Eqs 4.2-4.3, tau-b denominator), with and without ties.
#include <gtest/gtest.h>

#include <cmath>

#include "stats/kendall_tau_b.h"
#include "stats_fixtures.h"

namespace {

using namespace cm::stats;

// Straight from the definition: every pair, signs of the products; n1/n2 ties in x/y.
double brute_tau_b(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  long long s = 0, n1 = 0, n2 = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double p = (x[i] - x[j]) * (y[i] - y[j]);
      s += (p > 0) - (p < 0);
      n1 += x[i] == x[j];
      n2 += y[i] == y[j];
    }
  const long long n0 = static_cast<long long>(n) * (n - 1) / 2;
  if (n1 == n0 || n2 == n0) return 0;
  return s / std::sqrt(double(n0 - n1) * double(n0 - n2));
}

struct Case {
  int n, x_levels, y_levels;
};

class KendallCases : public ::testing::TestWithParam<Case> {};

TEST_P(KendallCases, PairsAndMergeEqualBruteForce) {
  const Case c = GetParam();
  std::mt19937_64 rng(1000 + c.n * 7 + c.x_levels * 3 + c.y_levels);
  for (int rep = 0; rep < 20; ++rep) {
    auto x = test_stats::sample(c.n, rng, c.x_levels);
    auto y = rep % 2 ? test_stats::sample(c.n, rng, c.y_levels) : test_stats::noisy_response(x, 0.2, rng);
    if (c.y_levels > 0 && rep % 2 == 0)
      for (double& v : y) v = std::round(v * c.y_levels) / c.y_levels;  // ties in y
    const double ref = brute_tau_b(x, y);
    EXPECT_NEAR(kendall_tau_b(x, y, KendallMethod::Pairs), ref, 1e-12) << "n=" << c.n << " rep=" << rep;
    EXPECT_NEAR(kendall_tau_b(x, y, KendallMethod::Merge), ref, 1e-12) << "n=" << c.n << " rep=" << rep;
    EXPECT_NEAR(kendall_tau_b(x, y), ref, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, KendallCases,
                         ::testing::Values(Case{3, 0, 0}, Case{4, 0, 0}, Case{5, 2, 0}, Case{7, 0, 2}, Case{16, 0, 0},
                                           Case{33, 3, 3}, Case{34, 0, 0}, Case{64, 5, 0}, Case{100, 0, 4},
                                           Case{257, 6, 6}, Case{500, 0, 0}, Case{999, 20, 3}));

TEST(Kendall, MonotoneGivesPlusMinusOne) {
  std::vector<double> x{1, 2, 3, 4, 5, 6}, up{0.1, 0.5, 0.7, 2, 9, 10}, down{6, 5, 4, 3, 2, 1};
  for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge}) {
    EXPECT_DOUBLE_EQ(kendall_tau_b(x, up, m), 1.0);
    EXPECT_DOUBLE_EQ(kendall_tau_b(x, down, m), -1.0);
  }
}

TEST(Kendall, ConstantXGivesZeroAndConstantYIsFlagged) {
  std::vector<double> c(10, 3.0), y{1, 2, 3, 4, 5, 6, 7, 8, 9, 0};
  for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge}) {
    EXPECT_EQ(kendall_tau_b(c, y, m), 0.0);
    EXPECT_EQ(kendall_tau_b(y, c, m), 0.0);
  }
  EXPECT_TRUE(prepare_responses(c).constant);
  EXPECT_FALSE(prepare_responses(y).constant);
}

TEST(Kendall, TiesInBothWithKnownValue) {
  // x = (1,1,2,2), y = (1,2,1,2): no concordant/discordant pairs beyond ties -> 0;
  // x = (1,1,2,3), y = (1,1,2,2): C = 4, D = 0, n1 = 1, n2 = 2, n0 = 6 -> 4 / sqrt(5 * 4).
  EXPECT_NEAR(kendall_tau_b({1, 1, 2, 2}, {1, 2, 1, 2}, KendallMethod::Merge), 0.0, 1e-15);
  for (KendallMethod m : {KendallMethod::Pairs, KendallMethod::Merge})
    EXPECT_NEAR(kendall_tau_b({1, 1, 2, 3}, {1, 1, 2, 2}, m), 4.0 / std::sqrt(20.0), 1e-15);
}

TEST(Kendall, AutoSwitchesAtTheMeasuredCounts) {
  EXPECT_EQ(resolve_kendall_method(KendallMethod::Auto, kKendallMergeFromCpu - 1, false), KendallMethod::Pairs);
  EXPECT_EQ(resolve_kendall_method(KendallMethod::Auto, kKendallMergeFromCpu, false), KendallMethod::Merge);
  EXPECT_EQ(resolve_kendall_method(KendallMethod::Auto, kKendallMergeFromOpenCL, true), KendallMethod::Merge);
  EXPECT_EQ(resolve_kendall_method(KendallMethod::Pairs, 5000, false), KendallMethod::Pairs);
  // The OpenCL pair kernel holds a vertex in private memory: bounded n.
  EXPECT_EQ(resolve_kendall_method(KendallMethod::Pairs, kKendallPairsMaxNOpenCL + 1, true), KendallMethod::Merge);
}

}  // namespace
