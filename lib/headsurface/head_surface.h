#pragma once
// HeadSurface: the scalp (a closed TriangleMesh, image coordinates, mm) as the coil planning sees
// it ([Matthaeus2008] Sec. 3.4.1, 3.4.2, 5.1.1): the queries of meshquery::MeshQuery (ray casts, closest
// points, signed distance on one Embree scene) plus
//  - the surface normal from the neighbourhood of a point: the mean of the unit face normals
//    weighted by area * (1 - (|centroid - p| / r)^2) over the faces whose centroid lies within the
//    radius r of p (r = 10 mm by default); the closest face's normal when no centroid does;
//  - the area-weighted centroid (a default head centre for the trajectory heuristic).
// Throws cm::InputError for an invalid mesh (validate_mesh) and when Embree cannot build the scene.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/triangle_mesh.h"
#include "meshquery/mesh_query.h"

namespace cm::headsurface {

using meshquery::ClosestPoint;
using meshquery::ClosestPoints;
using meshquery::RayHit;
using meshquery::RayHits;

class HeadSurface : public meshquery::MeshQuery {
 public:
  // `source` names the mesh in error messages.
  explicit HeadSurface(TriangleMesh mesh, const std::string& source = "head mesh")
      : MeshQuery(std::move(mesh), source) {}
  // Any mesh io::read_mesh reads (.vtp, .stl, .ply, .obj, .gii, FreeSurfer), named by its path.
  static std::unique_ptr<HeadSurface> load(const std::string& path);

  // Unit outward normal at p from the faces within radius_mm (see above).
  Eigen::Vector3d normal(const Eigen::Vector3d& p, double radius_mm = 10) const;
  // Area-weighted centroid of the surface.
  Eigen::Vector3d centroid() const;
};

}  // namespace cm::headsurface
