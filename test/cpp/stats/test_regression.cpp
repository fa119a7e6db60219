// Regression maps (stats/regression.h): planted models recovered, linear against its closed form
// (rho^2), the OpenCL float fit against the double CPU reference, degenerate and bad input. The
// independent reference, SciPy's least_squares from the same starts, is in test/python/test_regression.py.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "opencl/opencl_runtime.h"
#include "stats/pearson.h"
#include "stats/regression.h"
#include "support/input_error.h"

namespace {

using namespace cm::stats;
using cm::test::expect_input_error;

double sigmoid4(double x, double x0, double r, double amp, double y0) {
  return y0 + (amp - y0) / (1 + std::exp(-r * (x - x0)));
}

// V vertices x n pulses (vertex-major); vertex 0 drives the responses through a sigmoid.
struct Session {
  int V, n;
  std::vector<double> X, y;
};

Session planted(int V, int n, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(40.0, 120.0);
  std::normal_distribution<double> N(0.0, 1.0);
  Session s{V, n, std::vector<double>(size_t(V) * n), std::vector<double>(n)};
  for (double& x : s.X) x = static_cast<float>(U(rng));
  for (int i = 0; i < n; ++i) s.y[i] = sigmoid4(s.X[i], 80.0, 0.15, 2.0, 0.05) * std::exp(noise * N(rng));
  return s;
}

TEST(Regression, NoiselessSigmoidIsRecovered) {
  Session s = planted(4, 60, 0.0, 1);
  const PreparedResponses y = prepare_responses(s.y);
  RegressionMap m = regression_map_cpu(RegressionModel::Sigmoid4, y, vertex_major(s.X.data(), s.V, s.n));
  EXPECT_NEAR(m.r2[0], 1.0, 1e-9);
  EXPECT_NEAR(m.parameters[0][0], 80.0, 1e-4);  // x0
  EXPECT_NEAR(m.parameters[1][0], 0.15, 1e-6);  // r
  EXPECT_NEAR(m.parameters[2][0], 2.0, 1e-6);   // amp
  EXPECT_NEAR(m.parameters[3][0], 0.05, 1e-6);  // y0
  for (int v = 1; v < s.V; ++v) EXPECT_LT(m.r2[v], 0.5) << v;
  EXPECT_EQ(m.parameter_names, (std::vector<std::string>{"x0", "r", "amp", "y0"}));
}

TEST(Regression, NoiselessExponentialIsRecovered) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> U(40.0, 120.0);
  const int n = 30;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = U(rng);
    y[i] = 0.1 + std::exp(0.05 * (x[i] - 100.0));
  }
  double p[3];
  const double r2 = regression_value(RegressionModel::Exponential, x.data(), 1, prepare_responses(y), p);
  EXPECT_NEAR(r2, 1.0, 1e-9);
  EXPECT_NEAR(p[0], 100.0, 1e-4);
  EXPECT_NEAR(p[1], 0.05, 1e-7);
  EXPECT_NEAR(p[2], 0.1, 1e-7);
}

TEST(Regression, LinearIsPearsonSquaredAndTheLeastSquaresLine) {
  Session s = planted(50, 25, 0.3, 3);
  const PreparedResponses y = prepare_responses(s.y);
  RegressionMap m = regression_map_cpu(RegressionModel::Linear, y, vertex_major(s.X.data(), s.V, s.n));
  for (int v = 0; v < s.V; ++v) {
    const double* x = s.X.data() + size_t(v) * s.n;
    const double rho = pearson(x, 1, y);
    EXPECT_NEAR(m.r2[v], rho * rho, 1e-12);
    // Normal equations of y = a + b x, solved directly.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < s.n; ++i) sx += x[i], sy += s.y[i], sxx += x[i] * x[i], sxy += x[i] * s.y[i];
    const double b = (s.n * sxy - sx * sy) / (s.n * sxx - sx * sx), a = (sy - b * sx) / s.n;
    EXPECT_NEAR(m.parameters[0][v], b, 1e-10 * std::abs(b) + 1e-14);
    EXPECT_NEAR(m.parameters[1][v], a, 1e-9 * std::abs(a) + 1e-12);
  }
}

TEST(Regression, DegenerateInputGivesZerosNeverNaN) {
  Session s = planted(3, 20, 0.2, 4);
  for (int i = 0; i < s.n; ++i) s.X[1 * s.n + i] = 55.0;  // constant field at vertex 1
  const PreparedResponses y = prepare_responses(s.y);
  for (auto model : {RegressionModel::Linear, RegressionModel::Exponential, RegressionModel::Sigmoid4}) {
    RegressionMap m = regression_map_cpu(model, y, vertex_major(s.X.data(), s.V, s.n));
    EXPECT_EQ(m.r2[1], 0.0);
    for (const auto& p : m.parameters) EXPECT_EQ(p[1], 0.0);
    for (double r : m.r2) EXPECT_TRUE(std::isfinite(r) && r >= 0 && r <= 1);
    RegressionMap c =
        regression_map_cpu(model, prepare_responses(std::vector<double>(s.n, 1.5)), vertex_major(s.X.data(), s.V, s.n));
    for (double r : c.r2) EXPECT_EQ(r, 0.0);
  }
}

TEST(Regression, TooFewPulsesForTheModelIsAnInputError) {
  Session s = planted(2, 7, 0.2, 5);
  const PreparedResponses y = prepare_responses(s.y);
  expect_input_error([&] { regression_map_cpu(RegressionModel::Sigmoid4, y, vertex_major(s.X.data(), s.V, s.n)); },
                     {"sigmoid4", "at least 8 pulses", "got 7"});
  EXPECT_NO_THROW(regression_map_cpu(RegressionModel::Exponential, y, vertex_major(s.X.data(), s.V, s.n)));
  expect_input_error([] { parse_regression_model("logistic"); }, {"logistic", "sigmoid4"});
  EXPECT_EQ(parse_statistic("r2-sigmoid"), Statistic::R2Sigmoid);
}

TEST(Regression, OpenCLMatchesTheCpuReference) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL device";
  Session s = planted(3000, 100, 0.25, 6);
  // Responses that several vertices explain partly: mix in a second driving vertex.
  for (int i = 0; i < s.n; ++i) s.y[i] += 0.5 * sigmoid4(s.X[size_t(7) * s.n + i], 70.0, 0.1, 1.0, 0.0);
  const PreparedResponses y = prepare_responses(s.y);
  for (auto model : {RegressionModel::Linear, RegressionModel::Exponential, RegressionModel::Sigmoid4}) {
    const RegressionMap c = regression_map_cpu(model, y, vertex_major(s.X.data(), s.V, s.n));
    const RegressionMap g = regression_map_opencl(model, y, vertex_major(s.X.data(), s.V, s.n));
    int worse = 0;
    double worst = 0;
    for (int v = 0; v < s.V; ++v) {
      ASSERT_TRUE(std::isfinite(g.r2[v]));
      worst = std::max(worst, c.r2[v] - g.r2[v]);
      worse += g.r2[v] < c.r2[v] - 1e-3;
    }
    EXPECT_EQ(worse, 0) << regression_model_name(model) << " worst " << worst;
    EXPECT_NEAR(g.r2[0], c.r2[0], 1e-4);
    for (size_t k = 0; k < c.parameters.size(); ++k)
      EXPECT_NEAR(g.parameters[k][0], c.parameters[k][0], 2e-3 * std::abs(c.parameters[k][0]) + 1e-4)
          << regression_model_name(model) << " " << c.parameter_names[k];
  }
}

}  // namespace
