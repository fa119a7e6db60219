// corticomap.headmodel: the virtual head outline ([Matthaeus2008] §3.3.2; lib/headmodel) from a NIfTI MRI
// or from digitised points. Meshes out as (vertices (N, 3) float64 mm, faces (F, 3) int32,
// normals (N, 3) outward unit vectors).
#include "convert.h"
#include "headmodel/head_from_mri.h"
#include "headmodel/head_from_points.h"
#include "headmodel/otsu_threshold.h"
#include "headmodel/surface_cleanup.h"

namespace cm::py_bindings {
namespace {
using namespace cm::headmodel;
using MeshTuple = std::tuple<PointMatrix, MeshFaces, PointMatrix>;
MeshTuple mesh_tuple(const TriangleMesh& m) { return {m.vertices, m.faces, m.normals}; }
}  // namespace

void bind_headmodel(py::module_& m) {
  auto hm = m.def_submodule("headmodel", "virtual head surface from an MRI or from digitised scalp points");
  bind_results<MriHead, EdgeCounts>(hm);
  def_options<MriHeadOptions>(
      hm, "from_mri", &head_from_mri,
      "NIfTI -> median -> threshold (Otsu when None) -> flying edges -> largest surface -> smoothing/decimation.",
      "path"_a);
  def_options<PointsHeadOptions>(
      hm, "from_points",
      [](const PointMatrix& points, const PointsHeadOptions& o) { return mesh_tuple(head_from_points(points, o)); },
      "CGAL reconstruction + smoothing: (vertices, faces, normals).", "points"_a);
  hm.def("otsu_threshold", &otsu_threshold, "values"_a, "bins"_a = 256,
         "Otsu's threshold over a histogram with `bins` bins.");
  hm.def(
      "smooth",
      [](const PointMatrix& v, const MeshFaces& f, int iterations, double pass_band) {
        return mesh_tuple(smooth_surface(mesh_from_numpy(v, f), iterations, pass_band));
      },
      "vertices"_a, "faces"_a, "iterations"_a = 10, "pass_band"_a = 0.1,
      "Windowed-sinc smoothing: (vertices, faces, normals).");
  hm.def(
      "count_edges", [](const PointMatrix& v, const MeshFaces& f) { return count_edges(mesh_from_numpy(v, f)); },
      "vertices"_a, "faces"_a, "Boundary and non-manifold edge counts (0, 0: watertight).");
}

}  // namespace cm::py_bindings
