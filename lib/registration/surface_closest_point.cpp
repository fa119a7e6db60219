#include "registration/surface_closest_point.h"

#include "core/input_error.h"
#include "core/validate.h"

namespace cm::registration {

SurfaceClosestPoint::SurfaceClosestPoint(const TriangleMesh& surface, ClosestPointBackend backend) {
  if (surface.faces.rows() == 0) throw InputError("registration surface: the mesh has no triangles");
  if (backend == ClosestPointBackend::embree)
    embree_ = std::make_unique<meshquery::MeshQuery>(surface, "registration surface");
  else
    cgal_ = std::make_unique<meshquery::AabbClosestPoint>(surface, "registration surface");
}

SurfaceClosestPoint::~SurfaceClosestPoint() = default;

void SurfaceClosestPoint::closest(const PointsRef& queries, PointMatrix& closest, Eigen::VectorXd& distance) const {
  const Eigen::Index n = queries.rows();
  require_finite(queries.data(), size_t(n), 3, "closest points: queries");
  closest.resize(n, 3);
  distance.resize(n);
#pragma omp parallel for schedule(static) if (n > 4000)
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = queries.row(i).transpose();
    const Eigen::Vector3d c = embree_ ? embree_->closest_point(q).point : cgal_->closest(q);
    closest.row(i) = c.transpose();
    distance(i) = (c - q).norm();
  }
}

}  // namespace cm::registration
