// corticomap.mapping: joining the shards of a resampled map (mapping/map_uncertainty.h): the FWE p values
// from null maxima and the bootstrap hotspot region from replicate hotspots, as the engine forms and names
// them.
#include <algorithm>

#include "convert.h"
#include "mapping/map_outputs.h"
#include "mapping/map_uncertainty.h"
#include "mapping/motor_map.h"

namespace cm::py_bindings {
namespace {

// Both FWE functions read the null maxima as MapResult.null_maxima holds them: sorted, at least one.
void check_null_maxima(const std::vector<double>& null_maxima) {
  if (null_maxima.empty()) throw py::value_error("null_maxima: expected at least one permutation maximum");
  if (!std::is_sorted(null_maxima.begin(), null_maxima.end()))
    throw py::value_error("null_maxima: expected ascending order (MapResult.null_maxima is sorted)");
}

}  // namespace

void bind_map_uncertainty(py::module_& m) {
  auto mp = py::reinterpret_borrow<py::module_>(m.attr("mapping"));
  using mapping::HotspotRegion;
  CM_CLASS(mp, HotspotRegion,
           "the bootstrap confidence region of a hotspot (mapping/map_uncertainty.h): confidence, n_bootstrap, "
           "hotspot_vertex, radius_mm, area_mm2, extent_mm (mm), hotspot_frequency, n_distinct_hotspots, "
           "hotspot_counts [(vertex, replicates)], mask (1 inside, per vertex)",
           confidence, n_bootstrap, hotspot_vertex, radius_mm, area_mm2, extent_mm, hotspot_frequency,
           n_distinct_hotspots, hotspot_counts, mask);
  mp.def(
      "fwe_p_values",
      [](const std::vector<double>& values, const std::vector<double>& null_maxima) {
        check_null_maxima(null_maxima);
        return mapping::fwe_p_values(values, null_maxima);
      },
      "values"_a, "null_maxima"_a,
      "(1 + #{null maxima >= value}) / (N + 1) per map value: the FWE-corrected p value ([Nichols2002]).");
  mp.def(
      "fwe_threshold",
      [](const std::vector<double>& null_maxima, double alpha) {
        check_null_maxima(null_maxima);
        if (!(alpha > 0 && alpha < 1)) throw py::value_error("alpha: expected a value in (0, 1)");
        return mapping::fwe_threshold(null_maxima, alpha);
      },
      "null_maxima"_a, "alpha"_a = 0.05, "The map value above which a vertex is significant at alpha.");
  mp.def(
      "hotspot_region",
      [](const PointMatrix& vertices, const MeshFaces& faces, int hotspot_vertex,
         const std::vector<int>& bootstrap_hotspots, double confidence) {
        const TriangleMesh cortex = mesh_from_numpy(vertices, faces, "vertices/faces");
        const auto V = static_cast<int>(cortex.vertices.rows());
        if (hotspot_vertex < 0 || hotspot_vertex >= V) throw py::value_error("hotspot_vertex: outside the mesh");
        if (bootstrap_hotspots.empty()) throw py::value_error("bootstrap_hotspots: expected at least one replicate");
        for (int v : bootstrap_hotspots)
          if (v < 0 || v >= V) throw py::value_error("bootstrap_hotspots: a vertex outside the mesh");
        if (!(confidence > 0 && confidence < 1)) throw py::value_error("confidence: expected a value in (0, 1)");
        return mapping::hotspot_region(cortex, hotspot_vertex, bootstrap_hotspots, confidence);
      },
      "vertices"_a, "faces"_a, "hotspot_vertex"_a, "bootstrap_hotspots"_a,
      "confidence"_a = mapping::MapOptions{}.confidence,
      "The bootstrap confidence region of hotspot_vertex from the replicates' hotspots, as `map --bootstrap` forms "
      "it.");
  mp.def("region_array_name", &mapping::region_array_name, py::arg("layer"), py::arg("confidence"),
         "The name of a layer's region mask in MapResult.maps: '<layer>_region<confidence in %, rounded>', e.g. "
         "('APB_kendall', 0.95) -> 'APB_kendall_region95'.");
}

}  // namespace cm::py_bindings
