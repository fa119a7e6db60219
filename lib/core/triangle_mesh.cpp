#include "core/triangle_mesh.h"

#include <cmath>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm {

namespace {

[[noreturn]] void bad_index(const std::string& source, long f, long long v, long n) {
  throw_input_error(source, 0,
                    "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                        " (expected an index in [0, " + std::to_string(n) + "))");
}

}  // namespace

MeshFaces faces_from_indices(const long long* indices, size_t n_faces, size_t n_vertices, const std::string& what) {
  require_count(double(n_vertices), limits::kMaxMeshVertices, what + ": number of vertices");
  require_count(double(n_faces), limits::kMaxMeshFaces, what + ": number of faces");
  MeshFaces faces(static_cast<Eigen::Index>(n_faces), 3);
  for (size_t i = 0; i < 3 * n_faces; ++i) {
    if (indices[i] < 0 || indices[i] >= static_cast<long long>(n_vertices))
      bad_index(what, long(i / 3), indices[i], long(n_vertices));
    faces.data()[i] = static_cast<int>(indices[i]);
  }
  return faces;
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source) {
  const long n = mesh.vertices.rows();
  if (n == 0) throw_input_error(source, 0, "mesh has no vertices (expected a triangle surface)");
  require_count(double(n), limits::kMaxMeshVertices, located(source, 0, "number of vertices"));
  require_count(double(mesh.faces.rows()), limits::kMaxMeshFaces, located(source, 0, "number of faces"));
  if (mesh.faces.rows() == 0)
    throw_input_error(source, 0, "mesh has no faces (expected a triangle surface, not a point cloud)");
  for (long i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.vertices(i, k)))
        throw_input_error(source, 0,
                          "vertex " + std::to_string(i) + " has a non-finite coordinate (expected finite mm)");
  for (long f = 0; f < mesh.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(f, k);
      if (v < 0 || v >= n) bad_index(source, f, v, n);
    }
  // Some zero-area faces are common in real meshes; a mesh of nothing else has no surface (every
  // normal would be zero, and --quantity normal silently zero everywhere).
  // |2 area|^2 against (1e-12 x the squared coordinate scale)^2: rounding noise is not area.
  double area2 = 0, scale2 = 0;
  for (long i = 0; i < n; ++i) scale2 = std::max(scale2, mesh.vertices.row(i).squaredNorm());
  const double floor2 = 1e-24 * scale2 * scale2;
  for (long f = 0; f < mesh.faces.rows() && !(area2 > floor2); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
                          c = mesh.vertices.row(mesh.faces(f, 2));
    area2 = std::max(area2, (b - a).cross(c - a).squaredNorm());
  }
  if (!(area2 > floor2))
    throw_input_error(source, 0, "every face has zero area (collinear or coincident vertices): no surface to work on");
}

}  // namespace cm
