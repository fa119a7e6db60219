#pragma once
// Test meshes: a unit cube and an icosphere, faces wound counter-clockwise seen from outside.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "core/triangle_mesh.h"

namespace cm::test {

// Unit cube [0,1]^3, faces wound counter-clockwise seen from outside.
inline TriangleMesh unit_cube() {
  TriangleMesh m;
  m.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.vertices.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  m.faces.resize(12, 3);
  m.faces << 0, 2, 3, 0, 3, 1,  // z = 0, normal -z
      4, 5, 7, 4, 7, 6,         // z = 1, +z
      0, 1, 5, 0, 5, 4,         // y = 0, -y
      2, 6, 7, 2, 7, 3,         // y = 1, +y
      0, 4, 6, 0, 6, 2,         // x = 0, -x
      1, 3, 7, 1, 7, 5;         // x = 1, +x
  return m;
}

// Where an icosphere's new vertices go onto the sphere.
enum class SphereProjection {
  at_end,      // subdivide the flat icosahedron, then project every vertex (the io and planning tests)
  each_level,  // push each edge midpoint onto the unit sphere as it is made (mapping, synthetic head)
};

// Icosahedron subdivided `levels` times, vertices on the sphere of radius r, faces outward; no
// normals (see io/per_vertex_normals.h).
inline TriangleMesh icosphere(int levels, double r = 1.0, SphereProjection projection = SphereProjection::at_end) {
  const bool each = projection == SphereProjection::each_level;
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  if (each)
    for (auto& p : v) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(each ? Eigen::Vector3d((v[size_t(a)] + v[size_t(b)]).normalized())
                       : Eigen::Vector3d((v[size_t(a)] + v[size_t(b)]) / 2));
      return mid[key] = int(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> g;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.insert(g.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    f.swap(g);
  }
  TriangleMesh m;
  m.vertices.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    m.vertices.row(Eigen::Index(i)) =
        each ? Eigen::Vector3d(r * v[i]).transpose() : Eigen::Vector3d(v[i] * (r / v[i].norm())).transpose();
  m.faces.resize(Eigen::Index(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.faces.row(Eigen::Index(i)) = f[i].transpose();
  return m;
}

}  // namespace cm::test
