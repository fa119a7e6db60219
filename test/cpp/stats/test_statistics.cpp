// Pearson, correlation ratio and NMI against direct implementations of [Matthaeus2008]'s formulas
// (Eqs 4.4, 4.14, 4.5-4.8) written independently here; the CPU map driver and its layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/input_error.h"
#include "stats/correlation_ratio.h"
#include "stats/normalized_mutual_information.h"
#include "stats/pearson.h"
#include "stats/stats_cpu.h"
#include "stats_fixtures.h"

namespace {

using namespace cm::stats;

double ref_pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const long double n = x.size();
  long double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i], sy += y[i], sxx += (long double)x[i] * x[i], syy += (long double)y[i] * y[i];
    sxy += (long double)x[i] * y[i];
  }
  return double((sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n)));
}

// Eq. 4.14 as printed, with normalised Gaussian densities g_j(x) = N(x; x_j, sigma).
double ref_ratio(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  const double sigma = 10 * (*std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end())) / n;
  auto g = [&](double at, double centre) {
    return std::exp(-0.5 * std::pow((at - centre) / sigma, 2)) / (sigma * std::sqrt(2 * M_PI));
  };
  long double sy = 0, syy = 0, sm2 = 0;
  for (size_t j = 0; j < n; ++j) sy += y[j], syy += (long double)y[j] * y[j];
  for (size_t i = 0; i < n; ++i) {
    long double num = 0, den = 0;
    for (size_t j = 0; j < n; ++j) num += y[j] * g(x[i], x[j]), den += g(x[i], x[j]);
    sm2 += (num / den) * (num / den);
  }
  return double(1 - (syy - sm2) / (syy - sy * sy / n));
}

// Eqs 4.5-4.8 with a dictionary of (x bin, y bin) counts; bins: equal width, Sturges, max -> last.
double ref_nmi(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  const int k = static_cast<int>(std::ceil(std::log2(n))) + 1;
  auto bins = [&](const std::vector<double>& v) {
    const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    std::vector<int> b(v.size());
    for (size_t i = 0; i < v.size(); ++i) b[i] = std::min(k - 1, int(std::floor((v[i] - lo) / (hi - lo) * k)));
    return b;
  };
  auto entropy = [&](const auto& counts) {
    double h = 0;
    for (const auto& [key, c] : counts) h -= double(c) / n * std::log(double(c) / n);
    return h;
  };
  const auto bx = bins(x), by = bins(y);
  std::map<int, int> cx, cy;
  std::map<std::pair<int, int>, int> cxy;
  for (int i = 0; i < n; ++i) ++cx[bx[i]], ++cy[by[i]], ++cxy[{bx[i], by[i]}];
  const double hx = entropy(cx), hy = entropy(cy), hxy = entropy(cxy);
  return (hx + hy - hxy) / std::min(hx, hy);
}

TEST(Statistics, MatchIndependentImplementations) {
  std::mt19937_64 rng(7);
  for (int n : {3, 5, 12, 34, 100, 400}) {
    for (int rep = 0; rep < 10; ++rep) {
      auto x = test_stats::sample(n, rng);
      auto y = rep % 3 ? test_stats::noisy_response(x, 0.05 * rep, rng) : test_stats::sample(n, rng);
      for (double& v : y) v = 3 + 2 * v;  // a non-zero mean: Eq. 4.14 is not shift invariant
      EXPECT_NEAR(pearson(x, y), ref_pearson(x, y), 1e-12) << n;
      EXPECT_NEAR(correlation_ratio(x, y), ref_ratio(x, y), 1e-11) << n;
      EXPECT_NEAR(normalized_mutual_information(x, y), ref_nmi(x, y), 1e-12) << n;
    }
  }
}

TEST(Statistics, FunctionalDependenceAndIndependence) {
  std::vector<double> x, lin, sq;
  for (int i = 0; i < 40; ++i) x.push_back(i * 0.1), lin.push_back(5 - 2 * i * 0.1);
  EXPECT_NEAR(pearson(x, lin), -1.0, 1e-14);
  // An injective x: every x bin maps to one y bin (y a function of x) -> NMI = 1.
  EXPECT_NEAR(normalized_mutual_information(x, lin), 1.0, 1e-12);
}

TEST(Statistics, ConstantInputsGiveZero) {
  std::vector<double> c(12, 2.0), y;
  for (int i = 0; i < 12; ++i) y.push_back(std::sin(i));
  using Fn = double (*)(const std::vector<double>&, const std::vector<double>&);
  for (Fn g : {Fn(&pearson), Fn(&correlation_ratio), Fn(&normalized_mutual_information)}) {
    EXPECT_EQ(g(c, y), 0.0);
    EXPECT_EQ(g(y, c), 0.0);
  }
}

TEST(Statistics, BadResponsesAreInputErrors) {
  EXPECT_THROW(prepare_responses({1.0, 2.0}), cm::InputError);
  EXPECT_THROW(prepare_responses({1.0, NAN, 2.0}), cm::InputError);
  try {
    prepare_responses({1.0, 2.0, 3.0, INFINITY}, "APB");
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pulse 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("APB"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pearson({1, 2, 3}, {1, 2, 3, 4}), cm::InputError);
}

TEST(Statistics, NamesRoundTrip) {
  for (Statistic s : all_statistics()) EXPECT_EQ(parse_statistic(statistic_name(s)), s);
  EXPECT_THROW(parse_statistic("tau"), cm::InputError);
  EXPECT_EQ(parse_response_kind("threshold"), ResponseKind::Threshold);
  EXPECT_THROW(parse_response_kind("mep"), cm::InputError);
  EXPECT_FALSE(hotspot_is_maximum(Statistic::CoG));
  EXPECT_TRUE(hotspot_is_maximum(Statistic::Kendall));
}

// A V x n matrix in both layouts gives the same maps as the per-vector functions; threshold data
// maps |tau|, |rho| and leaves eta, NMI unchanged.
TEST(StatisticMapCpu, LayoutsAndThreshold) {
  const int V = 57, n = 23;
  std::mt19937_64 rng(3);
  std::vector<double> vm(V * n), pm(V * n);
  for (int v = 0; v < V; ++v)
    for (int i = 0; i < n; ++i) pm[i * V + v] = vm[v * n + i] = std::uniform_real_distribution<double>(0, 1)(rng);
  std::vector<double> y = test_stats::sample(n, rng);
  const PreparedResponses r = prepare_responses(y);
  for (Statistic s : {Statistic::Kendall, Statistic::Pearson, Statistic::Ratio, Statistic::NMI}) {
    const auto a = statistic_map_cpu(s, r, vertex_major(vm.data(), V, n));
    const auto b = statistic_map_cpu(s, r, pulse_major(pm.data(), V, n));
    StatOptions thr;
    thr.kind = ResponseKind::Threshold;
    const auto t = statistic_map_cpu(s, r, vertex_major(vm.data(), V, n), thr);
    for (int v = 0; v < V; ++v) {
      EXPECT_EQ(a[v], b[v]);
      std::vector<double> x(vm.begin() + v * n, vm.begin() + (v + 1) * n), scratch;
      EXPECT_EQ(a[v], statistic_value(s, x.data(), 1, r, {}, scratch));
      const bool signed_stat = s == Statistic::Kendall || s == Statistic::Pearson;
      EXPECT_EQ(t[v], signed_stat ? std::fabs(a[v]) : a[v]);
    }
  }
  const auto z = statistic_map_cpu(Statistic::Kendall, prepare_responses(std::vector<double>(n, 1.0)),
                                   vertex_major(vm.data(), V, n));
  EXPECT_TRUE(std::all_of(z.begin(), z.end(), [](double v) { return v == 0.0; }));
  EXPECT_THROW(statistic_map_cpu(Statistic::CoG, r, vertex_major(vm.data(), V, n)), std::invalid_argument);
  EXPECT_THROW(statistic_map_cpu(Statistic::Pearson, r, vertex_major(vm.data(), V, n - 1)), std::invalid_argument);
}

}  // namespace

namespace {

// Responses spanning 20 orders of magnitude (issue 10, class 5): the prepared responses are
// centred and scaled in double, and both statistics match the long-double references; ordinary
// data keep their values (MatchIndependentImplementations above).
TEST(Statistics, ExtremeResponsesMatchReferences) {
  std::mt19937_64 rng(11);
  for (double outlier : {1e20, -1e20, 1e300, 1e-30}) {
    auto x = test_stats::sample(40, rng);
    auto y = test_stats::noisy_response(x, 0.1, rng);
    for (double& v : y) v += 1;
    y[13] = outlier;
    if (outlier == 1e-30)
      for (double& v : y) v *= 1e-30;  // all tiny: no underflow either
    const double p = pearson(x, y);
    ASSERT_TRUE(std::isfinite(p)) << outlier;
    // The references sum in long double (range to 1e4932), so 1e300^2 does not overflow there.
    EXPECT_NEAR(p, ref_pearson(x, y), 1e-9) << outlier;
    EXPECT_NEAR(correlation_ratio(x, y), ref_ratio(x, y), 1e-6) << outlier;
    const PreparedResponses r = prepare_responses(y);
    for (double c : r.centred) EXPECT_LE(std::abs(c), 1.0);
    EXPECT_LE(r.syy, double(r.n));
  }
}

}  // namespace
