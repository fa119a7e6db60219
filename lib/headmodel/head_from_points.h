#pragma once
// Virtual head outline from digitised scalp points when no MRI exists ([Matthaeus2008] §3.3.2: ~1000
// points, an interpolating surface reconstruction, then smoothing [172]). Three CGAL 5.5
// reconstructions, compared on the sample head in docs/registration.md:
//   advancing_front  Cohen-Steiner & Da: Delaunay-based advancing front, interpolates the points,
//                    open where there are no points (the default: most accurate there, see docs);
//   scale_space      Digne et al.: the points are first smoothed at a scale (jet fitting), then
//                    meshed by advancing front, and moved back to their original positions;
//   poisson          Kazhdan et al.: a watertight implicit surface from points with normals
//                    (jet-estimated, flipped to point away from the centroid; heads are star-shaped).
// Afterwards windowed-sinc smoothing and decimation (surface_cleanup.h) and outward normals. Points N x 3, mm.
#include <string>

#include "core/option_table.h"
#include "core/point_matrix.h"
#include "core/triangle_mesh.h"

namespace cm::headmodel {

enum class Reconstruction { advancing_front, scale_space, poisson };

// "afront" | "advancing-front", "scale-space", "poisson"; throws InputError otherwise.
Reconstruction parse_reconstruction(const std::string& name);
const char* reconstruction_name(Reconstruction r);  // "advancing-front", "scale-space", "poisson"

struct PointsHeadOptions {
  Reconstruction method = Reconstruction::advancing_front;
  int smooth_iterations = 10;  // windowed-sinc iterations after the reconstruction; 0: none
  int neighbours = 18;         // k for jet normal estimation / smoothing (poisson, scale_space)
  double max_edge = 0;         // advancing front, scale space: longest triangle edge (mm); 0: 3 x the
                               // mean distance to the 6 nearest points
  double decimate = 0;         // fraction of triangles removed after smoothing, [0, 1)
};
inline auto options(const PointsHeadOptions*) {
  using O = PointsHeadOptions;
  return option_table<O>(
      "PointsHeadOptions",
      choice("method", &O::method, parse_reconstruction, reconstruction_name,
             "--points: advancing-front, scale-space or poisson"),
      option("smooth", &O::smooth_iterations, "windowed-sinc smoothing iterations").cli(""),
      option("neighbours", &O::neighbours, "k for jet normal estimation / smoothing (poisson, scale-space)").cli(""),
      option("max_edge", &O::max_edge,
             "--points: longest triangle edge (mm) for advancing-front/scale-space; 0: 3 x mean point spacing"),
      option("decimate", &O::decimate, "fraction of triangles to remove, [0, 1)").cli(""));
}

// Throws InputError for fewer than 10 points, non-finite coordinates, a decimate fraction outside
// [0, 1), or an empty reconstruction.
TriangleMesh head_from_points(const PointsRef& points, const PointsHeadOptions& options = {});

// The raw reconstructions (no smoothing, orientation not fixed); implemented in the CGAL files.
TriangleMesh reconstruct_advancing_front(const PointsRef& points, double max_edge);
TriangleMesh reconstruct_scale_space(const PointsRef& points, int neighbours, double max_edge);
TriangleMesh reconstruct_poisson(const PointsRef& points, int neighbours);

}  // namespace cm::headmodel
