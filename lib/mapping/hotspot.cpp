#include "mapping/hotspot.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cm::mapping {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Hotspot find_hotspot(const std::vector<double>& values, const TriangleMesh& mesh, bool best_is_maximum, double within) {
  Hotspot h;
  const int n = static_cast<int>(values.size());
  if (n == 0) return h;
  int best = 0;
  for (int v = 1; v < n; ++v)
    if (best_is_maximum ? values[v] > values[best] : values[v] < values[best]) best = v;
  h.vertex = best;
  h.value = values[best];
  if (best < mesh.vertices.rows()) h.position_mm = mesh.vertices.row(best);
  auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double margin = best_is_maximum ? within * std::abs(h.value) : within * (*hi - *lo);
  std::vector<char> near(n);
  for (int v = 0; v < n; ++v) near[v] = best_is_maximum ? values[v] >= h.value - margin : values[v] <= h.value + margin;
  h.n_max_regions = count_regions(near, mesh);
  return h;
}

int count_regions(const std::vector<char>& in, const TriangleMesh& mesh) {
  const int n = static_cast<int>(in.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    for (int e = 0; e < 3; ++e) {
      int a = mesh.faces(f, e), b = mesh.faces(f, (e + 1) % 3);
      if (a < n && b < n && in[a] && in[b]) parent[find_root(parent, a)] = find_root(parent, b);
    }
  int regions = 0;
  for (int v = 0; v < n; ++v) regions += in[v] && find_root(parent, v) == v;
  return regions;
}

}  // namespace cm::mapping
