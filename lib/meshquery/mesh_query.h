#pragma once
// MeshQuery: one Embree 3 scene over a triangle mesh (mm) and the geometric queries every module
// asks of a surface (the head for planning, the registration surface, [Matthaeus2008] Sec. 3.3.3, 3.4):
//  - ray casts (rtcIntersect1, rtcIntersect16 for batches); Embree finds the triangle in float, the
//    distance is then recomputed in double on that triangle's plane; each ray is cast 3 times
//    (shifted 1e-3 mm across itself) so that none slips through an edge or vertex;
//  - the closest surface point (rtcPointQuery with an exact double triangle callback, Ericson's
//    region test, triangle_closest_point.h; the search radius is kept 1e-4 mm above the best
//    distance so float BVH bounds cannot cull the optimum; ties go to the lowest face index);
//  - the faces within a radius, inside/outside by ray parity, signed distance: + outside,
//    - inside; the sign from the closest face's normal when the closest point lies inside a face,
//    else by ray parity (majority of 3 fixed directions), so the mesh must be closed, faces wound
//    counter-clockwise seen from outside.
// All queries are const and thread-safe. The CGAL AABB tree (aabb_closest_point.h) is the
// alternative closest-point backend. Throws cm::InputError for an invalid mesh (validate_mesh)
// and when Embree cannot build the scene.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/point_matrix.h"
#include "core/triangle_mesh.h"

namespace cm::meshquery {

struct RayHit {
  bool hit = false;
  double distance_mm = 0;  // along the unit direction from the origin
  Eigen::Vector3d point{0, 0, 0};
  int face = -1;
  Eigen::Vector3d face_normal{0, 0, 0};  // unit, outward for counter-clockwise faces
};

struct ClosestPoint {
  Eigen::Vector3d point{0, 0, 0};
  double distance_mm = 0;
  int face = -1;
  bool in_face_interior = false;  // all barycentric weights > 1e-6 (not on an edge or vertex)
};

// The batched queries' results, one record per query row, described as columns.
struct RayHits {
  std::vector<RayHit> hits;
};
CM_DESCRIBE(RayHits, "first hits of rays; NaN distance and point, face -1 where a ray misses",
            (hit, numbers(column(&RayHits::hits, &RayHit::hit)), "(N,) bool"),
            (distance, column(&RayHits::hits, [](const RayHit& h) { return h.hit ? h.distance_mm : std::nan(""); }),
             "(N,) mm"),
            (point,
             column(&RayHits::hits,
                    [](const RayHit& h) { return h.hit ? h.point : Eigen::Vector3d::Constant(std::nan("")).eval(); }),
             "(N, 3)"),
            (face, numbers(column(&RayHits::hits, &RayHit::face)), "(N,)"))
struct ClosestPoints {
  std::vector<ClosestPoint> points;
};
CM_DESCRIBE(ClosestPoints, "closest surface points",
            (point, column(&ClosestPoints::points, &ClosestPoint::point), "(N, 3)"),
            (distance, column(&ClosestPoints::points, &ClosestPoint::distance_mm), "(N,) mm"),
            (face, numbers(column(&ClosestPoints::points, &ClosestPoint::face)), "(N,)"))

class MeshQuery {
 public:
  // `source` names the mesh in error messages.
  explicit MeshQuery(TriangleMesh mesh, const std::string& source = "mesh");
  ~MeshQuery();
  MeshQuery(const MeshQuery&) = delete;
  MeshQuery& operator=(const MeshQuery&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }

  // First hit along origin + t * direction, t in [t_min, t_max] (direction need not be unit; the
  // reported distance is along the normalised direction).
  RayHit ray_cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min = 0,
                  double t_max = 1e30) const;
  // Rows of origins and directions (N x 3), cast 16 at a time (rtcIntersect16); InputError when
  // their numbers of rows differ.
  RayHits ray_cast(const PointMatrix& origins, const PointMatrix& directions) const;

  ClosestPoint closest_point(const Eigen::Vector3d& p) const;
  // closest_point of each row of points (N x 3).
  ClosestPoints closest_points(const PointMatrix& points) const;
  // All faces with some point within radius_mm of p, ascending.
  std::vector<int> faces_within(const Eigen::Vector3d& p, double radius_mm) const;
  bool inside(const Eigen::Vector3d& p) const;
  double signed_distance(const Eigen::Vector3d& p) const;
  // signed_distance of each row of points (N x 3), mm.
  Eigen::VectorXd signed_distances(const PointMatrix& points) const;

  Eigen::Vector3d face_normal(int face) const;

 private:
  struct Scene;
  TriangleMesh mesh_;
  std::unique_ptr<Scene> scene_;
};

}  // namespace cm::meshquery
