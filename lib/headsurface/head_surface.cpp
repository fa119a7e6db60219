#include "headsurface/head_surface.h"

#include "io/read_mesh.h"

namespace cm::headsurface {
namespace {
Eigen::Vector3d vertex(const TriangleMesh& m, int i) { return m.vertices.row(i).transpose(); }
}  // namespace

std::unique_ptr<HeadSurface> HeadSurface::load(const std::string& path) {
  return std::make_unique<HeadSurface>(io::read_mesh(path), path);
}

Eigen::Vector3d HeadSurface::normal(const Eigen::Vector3d& p, double radius_mm) const {
  const TriangleMesh& m = mesh();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f : faces_within(p, radius_mm)) {
    const Eigen::Vector3d a = vertex(m, m.faces(f, 0)), b = vertex(m, m.faces(f, 1)), c = vertex(m, m.faces(f, 2));
    // |cross| = 2 area along the unit normal; the smooth fall-off to 0 at the radius keeps faces
    // that straddle the boundary from biasing the mean (whole faces enter or leave continuously).
    const double q = ((a + b + c) / 3 - p).squaredNorm() / (radius_mm * radius_mm);
    if (q < 1) sum += (1 - q) * (b - a).cross(c - a);
  }
  if (sum.norm() > 0) return sum.normalized();
  return face_normal(closest_point(p).face);
}

Eigen::Vector3d HeadSurface::centroid() const {
  const TriangleMesh& m = mesh();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (long f = 0; f < m.faces.rows(); ++f) {
    const Eigen::Vector3d a = vertex(m, m.faces(f, 0)), b = vertex(m, m.faces(f, 1)), c = vertex(m, m.faces(f, 2));
    const double w = (b - a).cross(c - a).norm();
    sum += w * (a + b + c) / 3;
    area += w;
  }
  return sum / area;
}

}  // namespace cm::headsurface
