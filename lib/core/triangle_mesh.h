#pragma once
// TriangleMesh: the surface every mapping, registration and viewer step works on.
// vertices (N x 3, mm), faces (F x 3, 0-based vertex indices, counter-clockwise seen from outside
// for closed surfaces) and normals (N x 3 unit vectors, area-weighted, see per_vertex_normals.h).
#include <Eigen/Core>
#include <string>

#include "core/point_matrix.h"

namespace cm {

using MeshFaces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct TriangleMesh {
  PointMatrix vertices;  // mm
  MeshFaces faces;       // 0-based indices into vertices
  PointMatrix normals;   // unit, one per vertex (zero for vertices no face uses)
};

// Throws InputError naming `source` (the file) and what was expected when the mesh has no
// vertices or faces, a non-finite coordinate (names the vertex) or a face index outside
// [0, N) (names the face).
// Also rejects meshes whose faces all have zero area (collinear or coincident vertices: no normal,
// no surface to map on) and more than limits::kMaxMeshVertices / kMaxMeshFaces elements.
void validate_mesh(const TriangleMesh& mesh, const std::string& source);

// Faces from 64-bit vertex indices (F x 3, row-major), as numpy or a file holds them: throws
// InputError naming `what` and the face when an index lies outside [0, n_vertices) (so 2^32 + k
// is an error, never k).
MeshFaces faces_from_indices(const long long* indices, size_t n_faces, size_t n_vertices, const std::string& what);

}  // namespace cm
