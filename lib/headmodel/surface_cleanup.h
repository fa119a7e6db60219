#pragma once
// Post-processing shared by both head-model paths ([Matthaeus2008] §3.3.2): windowed-sinc smoothing
// ([Taubin1996], VTK's vtkWindowedSincPolyDataFilter: no shrinkage, unlike Laplacian
// smoothing, the "smoothing [172]" of [Matthaeus2008]), quadric decimation, and outward orientation with
// area-weighted vertex normals (io/per_vertex_normals.h). Coordinates in mm.
#include <nlohmann/json.hpp>

#include "core/describe.h"
#include "core/triangle_mesh.h"

namespace cm::headmodel {

// iterations = 0 leaves the mesh as it is (< 0: InputError); pass_band in (0, 2], smaller is smoother.
TriangleMesh smooth_surface(const TriangleMesh& mesh, int iterations, double pass_band = 0.1);

// Removes the fraction `reduction` in [0, 1) of the triangles (0: unchanged).
TriangleMesh decimate_surface(const TriangleMesh& mesh, double reduction);
// InputError unless 0 <= reduction < 1 (NaN included); both head-model paths check it before any work.
void require_decimation_fraction(double reduction);

// Flips every face when sum_f ((b - a) x (c - a)) . (centroid_f - centroid of all vertices) < 0
// (for a closed surface that sum is 6 x its signed volume), then recomputes the normals, so a
// closed or head-like open surface ends up with outward normals.
void orient_outward(TriangleMesh& mesh);

// The faces in one canonical order: each face rotated to start at its smallest vertex index
// (orientation kept), the faces sorted, then the normals recomputed (their sums follow the face
// order). CGAL's reconstructions emit faces in an order that follows memory addresses, and so do the
// sums of the smoothing and the normals, so without this two calls in one process gave different meshes.
void sort_faces(TriangleMesh& mesh);

struct EdgeCounts {
  long boundary = 0, non_manifold = 0, total = 0;
};
CM_DESCRIBE(EdgeCounts, "edge counts of a surface (0, 0: a watertight manifold)",
            (boundary, "edges used by one face only"), (non_manifold, "edges used by more than two faces"), (total))
EdgeCounts count_edges(const TriangleMesh& mesh);
void to_json(nlohmann::json& j, const EdgeCounts& e);  // the described fields

}  // namespace cm::headmodel
