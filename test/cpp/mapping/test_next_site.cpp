// The adaptive next site (mapping/next_site.h): the criterion against a pair-by-pair brute force, the leading
// vertices and ranking ties, the candidate reader's errors, and the workflow on a synthetic sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "mapping/next_site.h"
#include "mapping/simulate_mapping.h"
#include "mapping_fixtures.h"
#include "support/input_error.h"
#include "support/temp_files.h"

namespace cm::mapping {
namespace {

int sgn(double x) { return (x > 0) - (x < 0); }

// C(p) straight from its definition: every pair a < b, every old pulse i.
double brute_concordance(const Eigen::MatrixXd& S, const Eigen::MatrixXd& C, const std::vector<double>& w, int p) {
  double num = 0, den = 0;
  for (int a = 0; a < S.rows(); ++a)
    for (int b = a + 1; b < S.rows(); ++b) {
      double c = 0;
      for (int i = 0; i < S.cols(); ++i) c += sgn(C(a, p) - S(a, i)) * sgn(C(b, p) - S(b, i));
      num += w[a] * w[b] * c / double(S.cols());
      den += w[a] * w[b];
    }
  return num / den;
}

TEST(NextSite, ConcordanceMatchesThePairwiseDefinition) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 100);
  const int K = 9, n = 13, P = 21;
  Eigen::MatrixXd S(K, n), C(K, P);
  for (int a = 0; a < K; ++a) {
    for (int i = 0; i < n; ++i) S(a, i) = std::round(U(rng));  // rounded: ties (sign 0) occur
    for (int p = 0; p < P; ++p) C(a, p) = std::round(U(rng));
  }
  std::vector<double> w(K);
  for (auto& x : w) x = U(rng) / 100;
  const auto c = site_concordance(S, C, w);
  ASSERT_EQ(c.size(), size_t(P));
  for (int p = 0; p < P; ++p) EXPECT_NEAR(c[p], brute_concordance(S, C, w, p), 1e-12) << p;
}

TEST(NextSite, ConcordanceOfExtremeAndSeparatingPulses) {
  // Two vertices, old fields (1, 2, 3) at both. A pulse above all (4, 4) orders every pair alike: +1; a pulse
  // at (0, 4) orders every pair oppositely: -1; one with equal fields to pulse 2, (2, 2), gives sgn 0 there.
  Eigen::MatrixXd S(2, 3), C(2, 3);
  S << 1, 2, 3, 1, 2, 3;
  C << 4, 0, 2, 4, 4, 2;
  const auto c = site_concordance(S, C, {1, 1});
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], -1.0);
  EXPECT_DOUBLE_EQ(c[2], 2.0 / 3.0);  // (+1 * +1) + 0 + (-1 * -1) over 3
  EXPECT_EQ(best_sites(c, 2), (std::vector<int>{1, 2}));
  // One leading vertex: no pairs, every score 0, ties by index.
  const auto one = site_concordance(S.topRows(1), C.topRows(1), {1});
  EXPECT_EQ(one, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(best_sites(one, 5), (std::vector<int>{0, 1, 2}));
}

TEST(NextSite, ConcordanceWeightsDefaultToOneAndSizesAreChecked) {
  Eigen::MatrixXd S(3, 2), C(3, 4);
  S << 1, 5, 2, 4, 3, 3;
  C << 0, 2, 6, 1, 3, 1, 5, 2, 2, 4, 0, 6;
  EXPECT_EQ(site_concordance(S, C, {}), site_concordance(S, C, {1, 1, 1}));
  test::expect_input_error([&] { site_concordance(S, C.topRows(2), {}); },
                           {"so_far and candidates", "leading vertex", "(3 and 2)"});
  test::expect_input_error([&] { site_concordance(S, C, {1, 1}); }, {"weights", "leading vertex"});
}

TEST(NextSite, VisitedCandidatesRankLast) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = a, c = a, turned = a;
  b(0, 3) = 1.5;                     // 1.5 mm from a
  c(0, 3) = 3.0;                     // 3 mm from a
  const double t = 20 * M_PI / 180;  // a's position, handle turned by 20 degrees about z
  turned.block<3, 3>(0, 0) << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  EXPECT_EQ(visited_sites({a, b, c, turned}, {a}, 2.0, 10.0), (std::vector<char>{1, 1, 0, 0}));
  EXPECT_EQ(visited_sites({a, b, c, turned}, {a}, 2.0, 25.0), (std::vector<char>{1, 1, 0, 1}));
  EXPECT_EQ(visited_sites({a, b}, {a}, 0.0, 10.0), (std::vector<char>{0, 0}));
  EXPECT_EQ(best_sites({0.1, 0.2, 0.3, -1.0}, 4, {0, 0, 0, 1}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(best_sites({0.1, 0.2, 0.3, -1.0}, 4), (std::vector<int>{3, 0, 1, 2}));
}

TEST(NextSite, LeadingVerticesAndBootstrapWeights) {
  const std::vector<double> v = {0.1, 0.9, 0.5, 0.9, -0.2};
  EXPECT_EQ(leading_vertices(v, true, 3).vertices, (std::vector<int>{1, 3, 2}));  // tie 1, 3: lower index first
  EXPECT_EQ(leading_vertices(v, false, 2).vertices, (std::vector<int>{4, 0}));
  EXPECT_EQ(leading_vertices(v, true, 99).vertices.size(), v.size());
  EXPECT_EQ(leading_vertices(v, true, 1).vertices, (std::vector<int>{1, 3}));  // the tie with the 1st is kept
  // A tie larger than kMaxLeadingTies: thinned to evenly spaced members (index order) after the better ones.
  std::vector<double> t(1000, 0.5);
  t[7] = 0.9;
  const auto thin = leading_vertices(t, true, 2).vertices;
  ASSERT_EQ(thin.size(), kMaxLeadingTies);
  EXPECT_EQ(thin[0], 7);
  EXPECT_EQ(thin[1], 0);
  EXPECT_EQ(thin.back(), int((kMaxLeadingTies - 2) * 999 / (kMaxLeadingTies - 1) + 1));
  const auto b = bootstrap_leading({5, 2, 5, 7, 2, 5});
  EXPECT_EQ(b.vertices, (std::vector<int>{5, 2, 7}));
  EXPECT_EQ(b.weights, (std::vector<double>{0.5, 2.0 / 6.0, 1.0 / 6.0}));
}

TEST(NextSite, CandidateFilesAreChecked) {
  auto write = [](const std::string& name, const std::string& text) { return test::write_temp(name, text); };
  const std::string I = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  const auto good = write("good.json", "{\"targets\": [{\"pose\": " + I + "}, {\"pose\": " + I + "}]}");
  const auto c = read_candidate_sites({good, good});
  EXPECT_EQ(c.poses.size(), 4u);
  EXPECT_EQ(c.indices, (std::vector<int>{0, 1, 0, 1}));
  const auto empty = write("empty.json", "{\"targets\": []}");
  test::expect_input_error([&] { read_candidate_sites({empty}); }, {"empty.json", "empty"});
  const auto nan = write("nan.json", "{\"targets\": [{\"pose\": " + I + "}, {\"pose\": [[null,0,0,0],[0,1,0,0]," +
                                         "[0,0,1,0],[0,0,0,1]]}]}");
  test::expect_input_error([&] { read_candidate_sites({nan}); }, {"nan.json", "targets[1].pose", "row 1"});
  const auto skew = write("skew.json", "{\"targets\": [{\"pose\": [[1,0.5,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}");
  test::expect_input_error([&] { read_candidate_sites({skew}); }, {"skew.json", "targets[0].pose"});
  const auto grid = write("notagrid.json", "{\"poses\": []}");
  test::expect_input_error([&] { read_candidate_sites({grid}); }, {"notagrid.json", "targets"});
  test::expect_input_error([&] { make_candidate_sites({}); }, {"no candidate poses"});
  Eigen::Matrix4d bad = Eigen::Matrix4d::Identity();
  bad(0, 3) = std::numeric_limits<double>::infinity();
  test::expect_input_error([&] { make_candidate_sites({Eigen::Matrix4d::Identity(), bad}); }, {"candidates[1]"});
}

TEST(NextSite, WorkflowRanksByTheCriterionAndChecksItsOptions) {
  const TriangleMesh cortex = test_mapping::icosphere(70, 3), scalp = test_mapping::icosphere(85, 3);
  const coil::Coil coil = test_mapping::figure8_rings();
  MappingSimulation sim;
  sim.hotspot_vertex = nearest_vertex(cortex, Eigen::Vector3d(0, 0, 70));
  sim.n_pulses = 6;
  const StimulationRecords rec = simulate_mapping(cortex, scalp, coil, sim);
  sim.n_pulses = 15, sim.seed = 9;
  const CandidateSites cand = make_candidate_sites(simulate_mapping(cortex, scalp, coil, sim).poses);
  NextSiteOptions o;
  o.map.device = field::Device::Cpu;
  o.map.field = FieldMode::Exact;
  o.leading = 8;
  o.count = 4;
  const NextSiteResult r = next_site(cortex, rec, coil, cand, o);
  ASSERT_EQ(r.ranked.size(), 4u);
  ASSERT_GE(r.leading.vertices.size(), 8u);  // 8 and those tied with the 8th
  EXPECT_EQ(r.n_pulses, 6);
  EXPECT_EQ(r.n_candidates, 15);
  EXPECT_EQ(r.leading.vertices.front(), r.hotspot.vertex);
  for (size_t k = 1; k < r.ranked.size(); ++k) EXPECT_LE(r.ranked[k - 1].concordance, r.ranked[k].concordance);
  for (double c : r.concordance) EXPECT_GE(c, r.ranked.front().concordance);
  EXPECT_EQ(r.ranked.front().pose, cand.poses[size_t(r.ranked.front().candidate)]);
  // The pulses so far as candidates too: every one visited, so the grid's candidates come first.
  CandidateSites both = cand;
  for (const auto& T : rec.poses) both.poses.push_back(T), both.files.emplace_back(), both.indices.push_back(0);
  const NextSiteResult rv = next_site(cortex, rec, coil, both, o);
  const auto vis = visited_sites(both.poses, rec.poses, o.visited_mm, o.visited_deg);
  for (size_t k = 15; k < vis.size(); ++k) EXPECT_TRUE(vis[k]) << k;
  EXPECT_EQ(rv.n_visited, int(std::count(vis.begin(), vis.end(), 1)));
  for (const auto& s : rv.ranked) EXPECT_FALSE(s.visited) << s.candidate;
  // Bootstrap leading candidates: the distinct replicate hotspots, weights summing to 1 (or the fallback).
  o.map.bootstrap = 30;
  const NextSiteResult rb = next_site(cortex, rec, coil, cand, o);
  if (rb.leading.source == "bootstrap") {
    double sum = 0;
    for (double w : rb.leading.weights) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GE(rb.leading.vertices.size(), 2u);
  } else {
    EXPECT_EQ(rb.leading.source, "top");
    EXPECT_FALSE(rb.warnings.empty());
  }
  o.map.bootstrap = 0;
  o.visited_mm = std::numeric_limits<double>::quiet_NaN();
  test::expect_input_error([&] { next_site(cortex, rec, coil, cand, o); }, {"--visited-mm"});
  o.visited_mm = 2;
  o.count = 0;
  test::expect_input_error([&] { next_site(cortex, rec, coil, cand, o); }, {"--count"});
  o.count = 1, o.leading = 1;
  test::expect_input_error([&] { next_site(cortex, rec, coil, cand, o); }, {"--leading"});
  o.leading = 8, o.muscle = "FDI";
  test::expect_input_error([&] { next_site(cortex, rec, coil, cand, o); }, {"--muscle", "FDI", "APB"});
}

}  // namespace
}  // namespace cm::mapping
