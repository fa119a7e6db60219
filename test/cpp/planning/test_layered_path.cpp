// Min-max path solvers on random layered graphs: [Matthaeus2008]'s edge-deletion algorithm, the layered DP and
// its lazy variant must reach identical optimal values; brute force confirms them on small graphs;
// greedy can only be worse or equal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/input_error.h"
#include "planning/layered_path.h"
#include "planning/weight_matrix_path.h"

using namespace cm::planning;

namespace {
struct RandomGraph {
  std::vector<int> sizes;
  std::vector<std::vector<double>> w;  // w[layer][a * size(layer+1) + b]
  double weight(int i, int a, int b) const { return w[i][a * sizes[i + 1] + b]; }
};

RandomGraph random_graph(std::mt19937_64& rng, int max_layers, int max_size, bool ties) {
  RandomGraph g;
  const int L = std::uniform_int_distribution<int>(2, max_layers)(rng);
  g.sizes = {1};
  for (int i = 1; i < L; ++i) g.sizes.push_back(std::uniform_int_distribution<int>(1, max_size)(rng));
  for (int i = 0; i + 1 < L; ++i) {
    std::vector<double> layer(g.sizes[i] * g.sizes[i + 1]);
    for (auto& x : layer)
      x = ties ? std::uniform_int_distribution<int>(0, 5)(rng) : std::uniform_real_distribution<double>(0, 100)(rng);
    g.w.push_back(layer);
  }
  return g;
}

double brute_force(const RandomGraph& g, int layer, int vertex, double so_far) {
  if (layer + 1 == static_cast<int>(g.sizes.size())) return so_far;
  double best = INFINITY;
  for (int b = 0; b < g.sizes[layer + 1]; ++b)
    best = std::min(best, brute_force(g, layer + 1, b, std::max(so_far, g.weight(layer, vertex, b))));
  return best;
}
}  // namespace

TEST(LayeredPath, GraphAlgorithmAndDPAgreeOn1000RandomGraphs) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const auto g = random_graph(rng, 26, 12, trial % 3 == 0);
    EdgeWeight w = [&](int i, int a, int b) { return g.weight(i, a, b); };
    std::uniform_real_distribution<double> frac(0, 1);
    std::vector<std::vector<double>> f = g.w;  // lower bound = weight * random factor in [0, 1]
    for (auto& l : f)
      for (auto& x : l) x = frac(rng);
    EdgeWeight lb = [&](int i, int a, int b) { return g.weight(i, a, b) * f[i][a * g.sizes[i + 1] + b]; };
    const auto graph = graph_algorithm_path(g.sizes, w);
    const auto dp = minmax_dp_path(g.sizes, w);
    const auto lazy = minmax_path_lazy(g.sizes, w, lb);
    const auto greedy = greedy_path(g.sizes, w);
    ASSERT_EQ(graph.value, dp.value) << "trial " << trial;
    ASSERT_EQ(lazy.value, dp.value) << "trial " << trial;
    // the reported path really has the reported value
    EXPECT_EQ(path_value(graph.vertex, w), graph.value);
    EXPECT_EQ(path_value(dp.vertex, w), dp.value);
    EXPECT_EQ(path_value(lazy.vertex, w), lazy.value);
    EXPECT_EQ(path_value(greedy.vertex, w), greedy.value);
    EXPECT_LE(dp.value, greedy.value);
    EXPECT_LE(lazy.edges_evaluated, dp.edges_evaluated);
  }
}

TEST(LayeredPath, SolversMatchBruteForceOnSmallGraphs) {
  std::mt19937_64 rng(12);
  int greedy_worse = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto g = random_graph(rng, 7, 5, trial % 2 == 0);
    EdgeWeight w = [&](int i, int a, int b) { return g.weight(i, a, b); };
    const double truth = brute_force(g, 0, 0, 0.0);
    EXPECT_EQ(graph_algorithm_path(g.sizes, w).value, truth);
    EXPECT_EQ(minmax_dp_path(g.sizes, w).value, truth);
    EXPECT_EQ(minmax_path_lazy(g.sizes, w, w).value, truth);
    EXPECT_EQ(minmax_path_lazy(g.sizes, w, w, true).value, truth);
    const double greedy = greedy_path(g.sizes, w).value;
    EXPECT_GE(greedy, truth);
    if (greedy > truth) ++greedy_worse;
  }
  EXPECT_GT(greedy_worse, 0);  // the comparison is not vacuous: greedy does lose on some graphs
}

TEST(LayeredPath, SingleLayerAndBadSizes) {
  EdgeWeight w = [](int, int, int) { return 1.0; };
  EXPECT_EQ(minmax_dp_path({1}, w).value, 0);
  EXPECT_EQ(graph_algorithm_path({1}, w).vertex.size(), 1u);
  EXPECT_THROW(minmax_dp_path({2, 3}, w), std::invalid_argument);
  EXPECT_THROW(graph_algorithm_path({1, 0}, w), std::invalid_argument);
}

TEST(LayeredPath, WeightMatricesGiveTheBruteForceOptimumAndNameABadMatrix) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    const auto g = random_graph(rng, 7, 5, trial % 2 == 0);
    std::vector<Eigen::MatrixXd> weights;
    for (size_t i = 0; i + 1 < g.sizes.size(); ++i) {
      Eigen::MatrixXd m(g.sizes[i], g.sizes[i + 1]);
      for (int a = 0; a < m.rows(); ++a)
        for (int b = 0; b < m.cols(); ++b) m(a, b) = g.weight(int(i), a, b);
      weights.push_back(m);
    }
    const double truth = brute_force(g, 0, 0, 0.0);
    for (PathSolver s : {PathSolver::optimal, PathSolver::dp, PathSolver::graph}) {
      const LayeredPath p = weight_matrix_path(weights, s);
      EXPECT_EQ(p.value, truth) << trial;
      EXPECT_EQ(p.vertex.size(), g.sizes.size()) << trial;
      EXPECT_EQ(path_value(p.vertex, [&g](int i, int a, int b) { return g.weight(i, a, b); }), truth) << trial;
    }
    EXPECT_GE(weight_matrix_path(weights, PathSolver::greedy).value, truth);
  }
  const Eigen::MatrixXd first = Eigen::MatrixXd::Ones(1, 2);
  try {
    weight_matrix_path({first, Eigen::MatrixXd::Ones(3, 1)});
    ADD_FAILURE() << "rows 3 after 2 columns accepted";
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("weights[1] must have shape"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd nan = Eigen::MatrixXd::Ones(2, 1);
  nan(1, 0) = std::nan("");
  EXPECT_THROW(weight_matrix_path({first, nan}), cm::InputError);
  EXPECT_THROW(weight_matrix_path({Eigen::MatrixXd(1, 0)}), cm::InputError);
}
