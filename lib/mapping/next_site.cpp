#include "mapping/next_site.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/input_error.h"
#include "core/json_members.h"
#include "core/validate.h"
#include "mapping/map_outputs.h"
#include "mapping/motor_map.h"

namespace cm::mapping {
namespace {

// Exact fields (leading vertices x poses) of the chosen quantity.
Eigen::MatrixXd leading_fields(const TriangleMesh& cortex, const std::vector<int>& vertices, const coil::Coil& coil,
                               const std::vector<Eigen::Matrix4d>& poses, const std::vector<double>& didt,
                               FieldQuantity quantity) {
  PointMatrix v(Eigen::Index(vertices.size()), 3), nrm(Eigen::Index(vertices.size()), 3);
  for (size_t k = 0; k < vertices.size(); ++k) {
    v.row(Eigen::Index(k)) = cortex.vertices.row(vertices[k]);
    nrm.row(Eigen::Index(k)) = cortex.normals.row(vertices[k]);
  }
  FieldMatrixInput in{&coil, nullptr, poses, didt, quantity, {}};
  // Pulse-major (X[i * V + v]) is column-major V x n.
  Eigen::MatrixXd X(v.rows(), Eigen::Index(poses.size()));
  if (X.size()) field_matrix_cpu(in, v, nrm, X.data());
  return X;
}

}  // namespace

LeadingCandidates leading_vertices(const std::vector<double>& values, bool best_is_maximum, int leading) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int a) { return best_is_maximum ? values[size_t(a)] : -values[size_t(a)]; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
  const size_t k = std::min(values.size(), size_t(std::max(leading, 0)));
  LeadingCandidates l;
  l.source = "top";
  if (k == 0) return l;
  // The tie group of the k-th: [tie_begin, tie_end) in `order`.
  size_t tie_begin = k - 1, tie_end = k;
  while (tie_begin > 0 && key(order[tie_begin - 1]) == key(order[k - 1])) --tie_begin;
  while (tie_end < order.size() && key(order[tie_end]) == key(order[k - 1])) ++tie_end;
  const size_t cap = std::max(k, kMaxLeadingTies);
  if (tie_end <= cap) {
    l.vertices.assign(order.begin(), order.begin() + std::ptrdiff_t(tie_end));
  } else {  // evenly spaced over the tie group (in index order) up to the cap
    l.vertices.assign(order.begin(), order.begin() + std::ptrdiff_t(tie_begin));
    const size_t group = tie_end - tie_begin, need = cap - tie_begin;
    for (size_t j = 0; j < need; ++j) l.vertices.push_back(order[tie_begin + j * group / need]);
  }
  l.weights.assign(l.vertices.size(), 1.0);
  return l;
}

LeadingCandidates bootstrap_leading(const std::vector<int>& bootstrap_hotspots) {
  std::map<int, int> counts;
  for (int v : bootstrap_hotspots) ++counts[v];
  std::vector<std::pair<int, int>> c(counts.begin(), counts.end());
  std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  LeadingCandidates l;
  l.source = "bootstrap";
  for (const auto& [v, n] : c) {
    l.vertices.push_back(v);
    l.weights.push_back(double(n) / double(bootstrap_hotspots.size()));
  }
  return l;
}

std::vector<double> site_concordance(const Eigen::MatrixXd& so_far, const Eigen::MatrixXd& candidates,
                                     std::vector<double> weights) {
  const Eigen::Index K = so_far.rows(), n = so_far.cols(), P = candidates.cols();
  if (candidates.rows() != K)
    throw InputError("so_far and candidates need one row per leading vertex (" + std::to_string(K) + " and " +
                     std::to_string(candidates.rows()) + ")");
  if (weights.empty()) weights.assign(size_t(K), 1.0);
  if (Eigen::Index(weights.size()) != K) throw InputError("weights: one per leading vertex (row)");
  std::vector<double> score(size_t(P), 0.0);
  // Pair normaliser sum_{a<b} w_a w_b = ((sum w)^2 - sum w^2) / 2.
  double sw = 0, sw2 = 0;
  for (double w : weights) sw += w, sw2 += w * w;
  const double pairs = (sw * sw - sw2) / 2;
  if (K < 2 || n == 0 || !(pairs > 0)) return score;
  // sum_{a<b} w_a w_b s_ai s_bi = ((sum_a w_a s_ai)^2 - sum_a w_a^2 s_ai^2) / 2 per pulse i, s = sgn(x(p) - x(i)).
  for (Eigen::Index p = 0; p < P; ++p) {
    double total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      double lin = 0, sq = 0;
      for (Eigen::Index a = 0; a < K; ++a) {
        const double d = candidates(a, p) - so_far(a, i);
        const double s = d > 0 ? 1.0 : d < 0 ? -1.0 : 0.0;
        lin += weights[size_t(a)] * s;
        sq += weights[size_t(a)] * weights[size_t(a)] * s * s;
      }
      total += (lin * lin - sq) / 2;
    }
    score[size_t(p)] = total / (pairs * double(n));
  }
  return score;
}

std::vector<int> best_sites(const std::vector<double>& scores, int count, const std::vector<char>& visited) {
  std::vector<int> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  auto seen = [&](int k) { return size_t(k) < visited.size() && visited[size_t(k)]; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return seen(a) != seen(b) ? seen(b) : scores[size_t(a)] < scores[size_t(b)]; });
  order.resize(std::min(order.size(), size_t(std::max(count, 0))));
  return order;
}

std::vector<char> visited_sites(const std::vector<Eigen::Matrix4d>& candidates,
                                const std::vector<Eigen::Matrix4d>& pulses, double mm, double deg) {
  std::vector<char> v(candidates.size(), 0);
  if (!(mm > 0)) return v;
  const double cos_max = std::cos(deg * M_PI / 180);
  for (size_t k = 0; k < candidates.size(); ++k)
    for (const auto& T : pulses)
      if ((T.block<3, 1>(0, 3) - candidates[k].block<3, 1>(0, 3)).norm() <= mm &&
          T.block<3, 1>(0, 1).dot(candidates[k].block<3, 1>(0, 1)) >= cos_max) {
        v[k] = 1;
        break;
      }
  return v;
}

void to_json(nlohmann::json& j, const RankedSite& s) { describe_json(j, s); }

void to_json(nlohmann::json& j, const NextSiteResult& r) {
  j = {{"muscle", r.muscle},
       {"stat", stats::statistic_name(r.statistic)},
       {"criterion", "leading-pair field-order concordance (lowest first)"},
       {"n_pulses", r.n_pulses},
       {"n_candidates", r.n_candidates},
       {"hotspot", r.hotspot},
       {"leading", {{"source", r.leading.source}, {"vertices", r.leading.vertices}, {"weights", r.leading.weights}}},
       {"ranked", r.ranked},
       {"concordance", r.concordance},
       {"n_visited", r.n_visited},
       {"warnings", r.warnings}};
}

NextSiteResult next_site(const TriangleMesh& cortex, const StimulationRecords& records, const coil::Coil& coil,
                         const CandidateSites& candidates, const NextSiteOptions& o) {
  if (o.count < 1)
    throw InputError("--count must be at least 1 (the number of poses returned), got " + std::to_string(o.count));
  if (o.leading < 2 || o.leading > kMaxLeading)
    throw InputError("--leading must lie in 2.." + std::to_string(kMaxLeading) + " (vertices whose pairs are " +
                     "separated), got " + std::to_string(o.leading));
  if (candidates.poses.empty()) throw InputError("--candidates: no candidate poses");
  require_finite(o.visited_mm, "--visited-mm");
  require_range(o.visited_deg, 0, 180, "--visited-deg");
  if (records.poses.empty()) throw InputError("--stimuli: no pulses so far");
  int muscle = 0;
  if (!o.muscle.empty()) {
    auto it = std::find(records.muscles.begin(), records.muscles.end(), o.muscle);
    if (it == records.muscles.end()) {
      std::string names;
      for (const auto& m : records.muscles) names += (names.empty() ? "" : ", ") + m;
      throw InputError("--muscle: no response column '" + o.muscle + "' in the stimuli (columns: " + names + ")");
    }
    muscle = int(it - records.muscles.begin());
  }
  StimulationRecords one = records;
  one.muscles = {records.muscles[size_t(muscle)]};
  one.responses = records.responses.col(muscle);

  if (o.map.statistics.size() != 1) throw InputError("--stat: next-site maps one statistic");
  if (o.map.permutations != 0 || o.map.artificial_zeros != 0)
    throw InputError("next-site: permutations and artificial zeros do not apply (the map ranks vertices)");
  const MapResult map = run_map(cortex, one, coil, o.map);  // checks the bootstrap count and the statistic

  NextSiteResult r;
  r.muscle = one.muscles[0];
  r.statistic = o.map.statistics[0];
  r.n_pulses = int(one.poses.size());
  r.n_candidates = int(candidates.poses.size());
  r.hotspot = map.hotspots[0];
  r.warnings = map.map.warnings;
  const MapLayer& layer = map.map.layers[0];
  if (o.map.bootstrap > 0) r.leading = bootstrap_leading(layer.bootstrap_hotspots);
  if (r.leading.vertices.size() < 2) {
    if (o.map.bootstrap > 0)
      r.warnings.push_back("every bootstrap replicate has the same hotspot: the leading candidates are the map's " +
                           std::to_string(o.leading) + " best vertices");
    r.leading = leading_vertices(layer.values, stats::hotspot_is_maximum(r.statistic), o.leading);
  }
  const Eigen::MatrixXd so_far = leading_fields(cortex, r.leading.vertices, coil, one.poses, one.didt, o.map.quantity);
  const std::vector<double> didt(candidates.poses.size(), one.didt.back());  // the next pulse: the last one's dI/dt
  const Eigen::MatrixXd cand = leading_fields(cortex, r.leading.vertices, coil, candidates.poses, didt, o.map.quantity);
  r.concordance = site_concordance(so_far, cand, r.leading.weights);
  int rank = 0;
  const std::vector<char> visited = visited_sites(candidates.poses, one.poses, o.visited_mm, o.visited_deg);
  r.n_visited = int(std::count(visited.begin(), visited.end(), 1));
  if (r.n_visited == r.n_candidates)
    r.warnings.push_back("every candidate has been stimulated already: ranked by the criterion alone");
  for (int k : best_sites(r.concordance, o.count, visited)) {
    RankedSite s;
    s.rank = ++rank;
    s.candidate = k;
    s.file = candidates.files[size_t(k)];
    s.index = candidates.indices[size_t(k)];
    s.pose = candidates.poses[size_t(k)];
    s.concordance = r.concordance[size_t(k)];
    s.visited = visited[size_t(k)] != 0;
    r.ranked.push_back(s);
  }
  return r;
}

}  // namespace cm::mapping
