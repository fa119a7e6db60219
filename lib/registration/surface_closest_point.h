#pragma once
// Exact closest points on a triangle surface (the ICP correspondence step, [Matthaeus2008] §3.3.3): for
// each query point q the point c on any triangle of the surface minimising |q - c|. Two
// backends of lib/meshquery, both exact (distances agree to 1e-13 mm): the Embree scene of
// meshquery::MeshQuery and meshquery::AabbClosestPoint (CGAL). Embree is the default: about 2 x
// faster per query in our measurements (docs/registration.md). Surface and queries in mm.
#include <memory>

#include "core/point_matrix.h"
#include "core/triangle_mesh.h"
#include "meshquery/aabb_closest_point.h"
#include "meshquery/mesh_query.h"

namespace cm::registration {

enum class ClosestPointBackend { embree, cgal_aabb };

class SurfaceClosestPoint {
 public:
  // Builds the index once; throws InputError when the mesh has no (non-degenerate) triangles.
  explicit SurfaceClosestPoint(const TriangleMesh& surface, ClosestPointBackend backend = ClosestPointBackend::embree);
  ~SurfaceClosestPoint();
  SurfaceClosestPoint(const SurfaceClosestPoint&) = delete;
  SurfaceClosestPoint& operator=(const SurfaceClosestPoint&) = delete;

  // closest.row(i) = closest surface point to queries.row(i); distance(i) = |queries.row(i) -
  // closest.row(i)| (mm). Thread-safe; large query sets run in parallel with OpenMP.
  void closest(const PointsRef& queries, PointMatrix& closest, Eigen::VectorXd& distance) const;

 private:
  std::unique_ptr<meshquery::MeshQuery> embree_;
  std::unique_ptr<meshquery::AabbClosestPoint> cgal_;
};

}  // namespace cm::registration
