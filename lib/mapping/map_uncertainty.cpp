#include "mapping/map_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>

#include "core/input_error.h"

namespace cm::mapping {
namespace {

// Both FWE functions read the null maxima as MotorMap's layers hold them: sorted, at least one.
void check_null_maxima(const std::vector<double>& null_maxima) {
  if (null_maxima.empty()) throw InputError("null_maxima: expected at least one permutation maximum");
  if (!std::is_sorted(null_maxima.begin(), null_maxima.end()))
    throw InputError("null_maxima: expected ascending order (MapResult.null_maxima is sorted)");
}

}  // namespace

std::vector<std::vector<int>> permutation_samples(int n, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<int>> out(count);
  for (auto& p : out) {
    p.resize(n);
    std::iota(p.begin(), p.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(p[i], p[rng() % static_cast<std::uint64_t>(i + 1)]);
  }
  return out;
}

std::vector<std::vector<int>> bootstrap_samples(int n, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<std::vector<int>> out(count, std::vector<int>(n));
  for (auto& p : out)
    for (int& i : p) i = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
  return out;
}

std::vector<double> fwe_p_values(const std::vector<double>& values, const std::vector<double>& null_maxima) {
  check_null_maxima(null_maxima);
  const double N = static_cast<double>(null_maxima.size());
  std::vector<double> p(values.size());
  for (size_t v = 0; v < values.size(); ++v) {
    const auto at_least = null_maxima.end() - std::lower_bound(null_maxima.begin(), null_maxima.end(), values[v]);
    p[v] = (1.0 + static_cast<double>(at_least)) / (N + 1.0);
  }
  return p;
}

double fwe_threshold(const std::vector<double>& null_maxima, double alpha) {
  check_null_maxima(null_maxima);
  if (!(alpha > 0 && alpha < 1)) throw InputError("alpha: expected a value in (0, 1), got " + std::to_string(alpha));
  const size_t N = null_maxima.size();
  const size_t k = static_cast<size_t>(std::ceil((1.0 - alpha) * static_cast<double>(N + 1) - 1e-9));
  return null_maxima[std::min(N, std::max<size_t>(k, 1)) - 1];
}

std::vector<double> vertex_areas(const TriangleMesh& m) {
  std::vector<double> a(m.vertices.rows(), 0.0);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d p0 = m.vertices.row(m.faces(f, 0)), p1 = m.vertices.row(m.faces(f, 1)),
                          p2 = m.vertices.row(m.faces(f, 2));
    const double third = 0.5 * (p1 - p0).cross(p2 - p0).norm() / 3.0;
    for (int e = 0; e < 3; ++e) a[m.faces(f, e)] += third;
  }
  return a;
}

HotspotRegion hotspot_region(const TriangleMesh& mesh, int h, const std::vector<int>& hotspots, double confidence) {
  HotspotRegion r;
  r.confidence = confidence;
  r.n_bootstrap = static_cast<int>(hotspots.size());
  r.hotspot_vertex = h;
  const Eigen::Index V = mesh.vertices.rows();
  if (h < 0 || h >= V)
    throw InputError("hotspot_vertex: " + std::to_string(h) + " is outside the mesh (" + std::to_string(V) +
                     " vertices)");
  if (hotspots.empty()) throw InputError("bootstrap_hotspots: expected at least one replicate");
  for (size_t k = 0; k < hotspots.size(); ++k)
    if (hotspots[k] < 0 || hotspots[k] >= V)
      throw InputError("bootstrap_hotspots[" + std::to_string(k) + "]: vertex " + std::to_string(hotspots[k]) +
                       " is outside the mesh (" + std::to_string(V) + " vertices)");
  if (!(confidence > 0 && confidence < 1))
    throw InputError("confidence: expected a value in (0, 1), got " + std::to_string(confidence));
  r.mask.assign(V, 0.0);
  std::map<int, int> counts;
  for (int b : hotspots) ++counts[b];
  r.hotspot_frequency = static_cast<double>(std::count(hotspots.begin(), hotspots.end(), h)) / hotspots.size();
  r.n_distinct_hotspots = static_cast<int>(counts.size());
  r.hotspot_counts.assign(counts.begin(), counts.end());
  std::stable_sort(r.hotspot_counts.begin(), r.hotspot_counts.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  const std::vector<double> area = vertex_areas(mesh);
  const double needed = confidence * static_cast<double>(hotspots.size()) - 1e-9;
  const Eigen::Vector3d ph = mesh.vertices.row(h);
  std::vector<int> inside;
  int held = 0;
  for (const auto& [v, count] : r.hotspot_counts) {
    if (held >= needed) break;
    held += count;
    r.mask[v] = 1.0;
    r.area_mm2 += area[v];
    r.radius_mm = std::max(r.radius_mm, (mesh.vertices.row(v).transpose() - ph).norm());
    inside.push_back(v);
  }
  if (inside.size() > kExactExtentVertices) {
    r.extent_mm = 2 * r.radius_mm;
    return r;
  }
  double extent2 = 0;
  for (size_t i = 0; i < inside.size(); ++i)
    for (size_t j = i + 1; j < inside.size(); ++j)
      extent2 = std::max(extent2, (mesh.vertices.row(inside[i]) - mesh.vertices.row(inside[j])).squaredNorm());
  r.extent_mm = std::sqrt(extent2);
  return r;
}

nlohmann::json to_json(const HotspotRegion& r) {
  nlohmann::ordered_json j;
  j["confidence"] = r.confidence;
  j["n_bootstrap"] = r.n_bootstrap;
  j["radius_mm"] = r.radius_mm;
  j["area_mm2"] = r.area_mm2;
  j["extent_mm"] = r.extent_mm;
  j["n_vertices"] = static_cast<long>(std::count(r.mask.begin(), r.mask.end(), 1.0));
  j["hotspot_frequency"] = r.hotspot_frequency;
  j["n_distinct_hotspots"] = r.n_distinct_hotspots;
  j["hotspot_counts"] = nlohmann::json::array();
  for (const auto& [v, c] : r.hotspot_counts) j["hotspot_counts"].push_back({v, c});
  return j;
}

}  // namespace cm::mapping
