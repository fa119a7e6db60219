#pragma once
// A head-like closed test surface made in the test: an ellipsoid (semi-axes 75, 95, 85 mm along
// x, y, z) with a Gaussian "nose" bump in front, triangulated from a subdivided icosahedron and
// wound outward; plus fiducials on it (nasion, lpa, rpa, C3, C4, Cz) in the layout of
// meshes/fsaverage_fiducials.json. Radial surface r(d) = r_ellipsoid(d) (1 + bump(d)).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/triangle_mesh.h"
#include "io/per_vertex_normals.h"
#include "support/meshes.h"

namespace cm::test {

inline double synthetic_head_radius(const Eigen::Vector3d& dir) {
  const Eigen::Vector3d d = dir.normalized();
  const double re =
      1.0 / std::sqrt(d.x() * d.x() / (75.0 * 75) + d.y() * d.y() / (95.0 * 95) + d.z() * d.z() / (85.0 * 85));
  const Eigen::Vector3d nose = Eigen::Vector3d(0, 1, -0.35).normalized();
  const double a = std::acos(std::min(1.0, d.dot(nose)));
  return re * (1 + 0.14 * std::exp(-a * a / (2 * 0.12 * 0.12)));
}

inline Eigen::Vector3d synthetic_head_point(const Eigen::Vector3d& dir) {
  return synthetic_head_radius(dir) * dir.normalized();
}

inline TriangleMesh synthetic_head(int subdivisions = 4) {
  TriangleMesh m = icosphere(subdivisions, 1.0, SphereProjection::each_level);  // unit directions
  for (Eigen::Index i = 0; i < m.vertices.rows(); ++i)
    m.vertices.row(i) = synthetic_head_point(m.vertices.row(i).transpose()).transpose();
  if (io::enclosed_volume(m.vertices, m.faces) < 0) m.faces.col(1).swap(m.faces.col(2));
  m.normals = io::per_vertex_normals(m.vertices, m.faces);
  return m;
}

inline std::map<std::string, Eigen::Vector3d> synthetic_head_fiducials() {
  auto at = [](double x, double y, double z) { return synthetic_head_point(Eigen::Vector3d(x, y, z)); };
  return {{"nasion", at(0, 1, -0.05)}, {"lpa", at(-1, 0, -0.1)},     {"rpa", at(1, 0, -0.1)},
          {"Cz", at(0, -0.05, 1)},     {"C3", at(-0.7, -0.05, 0.7)}, {"C4", at(0.7, -0.05, 0.7)}};
}

}  // namespace cm::test
