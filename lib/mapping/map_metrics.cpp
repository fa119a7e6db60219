#include "mapping/map_metrics.h"

#include <algorithm>

#include "mapping/hotspot.h"
#include "mapping/map_uncertainty.h"

namespace cm::mapping {
nlohmann::json to_json(const MapMetrics& m) {
  nlohmann::ordered_json j;
  j["fraction"] = m.fraction;
  j["area_mm2"] = m.area_mm2;
  j["volume"] = m.volume;
  j["cog_mm"] = {m.cog_mm.x(), m.cog_mm.y(), m.cog_mm.z()};
  j["n_regions"] = m.n_regions;
  j["hotspot_to_cog_mm"] = m.hotspot_to_cog_mm;
  return j;
}

MapMetrics map_metrics(const std::vector<double>& values, const TriangleMesh& mesh, bool best_is_maximum,
                       int hotspot_vertex, double fraction) {
  MapMetrics m;
  m.fraction = fraction;
  const int n = static_cast<int>(std::min<Eigen::Index>(values.size(), mesh.vertices.rows()));
  if (n == 0) return m;
  std::vector<double> g(n);
  for (int v = 0; v < n; ++v) g[v] = best_is_maximum ? values[v] : 1.0 - values[v];
  const double gmax = *std::max_element(g.begin(), g.end());
  if (!(gmax > 0)) return m;
  const double threshold = fraction * gmax;
  const std::vector<double> area = vertex_areas(mesh);
  std::vector<char> in(n);
  double w = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v = 0; v < n; ++v) {
    in[v] = g[v] >= threshold;
    if (!in[v]) continue;
    m.area_mm2 += area[v];
    m.volume += area[v] * g[v];
    w += area[v] * g[v];
    c += area[v] * g[v] * mesh.vertices.row(v).transpose();
  }
  if (w > 0) m.cog_mm = c / w;
  m.n_regions = count_regions(in, mesh);
  if (hotspot_vertex >= 0 && hotspot_vertex < n)
    m.hotspot_to_cog_mm = (mesh.vertices.row(hotspot_vertex).transpose() - m.cog_mm).norm();
  return m;
}

}  // namespace cm::mapping
