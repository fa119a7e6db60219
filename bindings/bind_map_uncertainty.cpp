// corticomap.mapping: joining the shards of a resampled map (mapping/map_uncertainty.h): the FWE p values
// from null maxima and the bootstrap hotspot region from replicate hotspots, as the engine forms and names
// them. The input checks are the library's (cm::InputError, ValueError here).
#include "convert.h"
#include "mapping/map_outputs.h"
#include "mapping/map_uncertainty.h"
#include "mapping/motor_map.h"

namespace cm::py_bindings {

void bind_map_uncertainty(py::module_& m) {
  auto mp = py::reinterpret_borrow<py::module_>(m.attr("mapping"));
  using mapping::HotspotRegion;
  bind_result<mapping::HotspotRegion>(mp);
  mp.def("fwe_p_values", &mapping::fwe_p_values, "values"_a, "null_maxima"_a,
         "(1 + #{null maxima >= value}) / (N + 1) per map value: the FWE-corrected p value ([Nichols2002]).");
  mp.def("fwe_threshold", &mapping::fwe_threshold, "null_maxima"_a, "alpha"_a = 0.05,
         "The map value above which a vertex is significant at alpha.");
  mp.def(
      "hotspot_region",
      [](const PointMatrix& vertices, const MeshFaces& faces, int hotspot_vertex,
         const std::vector<int>& bootstrap_hotspots, double confidence) {
        return mapping::hotspot_region(mesh_from_numpy(vertices, faces, "vertices/faces"), hotspot_vertex,
                                       bootstrap_hotspots, confidence);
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
