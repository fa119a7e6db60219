// corticomap.mapping.next_site: the adaptive next coil site (mapping/next_site.h), and the criterion on given
// field profiles. Poses (n, 4, 4) ^M T_C, mm, A/s; same names and defaults as `corticomap next-site`.
#include "convert.h"
#include "mapping/map_options.h"
#include "mapping/next_site.h"

namespace cm::py_bindings {
using namespace cm::mapping;

void bind_next_site(py::module_& m) {
  py::module_ mp = m.attr("mapping").cast<py::module_>();
  bind_results<RankedSite, NextSiteResult>(mp);

  using NO = NextSiteOptions;
  def_options<NO>(
      mp, "next_site",
      [](const PointMatrix& vertices, const MeshFaces& faces, const std::vector<Pose>& poses,
         const Eigen::MatrixXd& responses, const coil::Coil& coil, const std::vector<Pose>& candidates,
         const std::optional<std::vector<std::string>>& muscles, const Floats& didt, const NO& o) {
        return next_site(mesh_from_numpy(vertices, faces, "vertices/faces"),
                         stimulation_records(poses, responses, muscles, didt), coil, make_candidate_sites(candidates),
                         o);
      },
      "The best `count` of the candidate coil poses (n, 4, 4) ^M T_C for the next pulse, given the pulses so far "
      "(poses (n, 4, 4), responses (n,) or (n, m)) on the cortex (vertices (N, 3) mm, faces (F, 3)): the lowest "
      "field-order concordance of the map's leading candidate pairs (mapping/next_site.h); same names and "
      "defaults as `corticomap next-site`. Returns a NextSiteResult.",
      "vertices"_a, "faces"_a, "poses"_a, "responses"_a, "coil"_a, "candidates"_a, "muscles"_a = py::none(),
      "didt"_a = py::none());
  mp.def(
      "read_candidates", [](const std::vector<std::string>& paths) { return read_candidate_sites(paths).poses; },
      "paths"_a, "candidate poses (n, 4, 4) ^M T_C from `corticomap plan grid` JSON outputs (concatenated in order)");
  mp.def(
      "site_concordance",
      [](const Eigen::MatrixXd& so_far, const Eigen::MatrixXd& candidates, const Floats& weights) {
        return site_concordance(so_far, candidates, weights.value_or(std::vector<double>{}));
      },
      "so_far"_a, "candidates"_a, "weights"_a = py::none(),
      "The criterion C(p) (n_candidates,) from field profiles: so_far (n_leading, n_pulses) and candidates "
      "(n_leading, n_candidates) field values at the leading vertices; weights (n_leading,), default 1.");
  mp.def(
      "visited_sites",
      [](const std::vector<Pose>& candidates, const std::vector<Pose>& pulses, double mm, double deg) {
        return to_column(visited_sites(candidates, pulses, mm, deg));
      },
      "candidates"_a, "pulses"_a, "visited_mm"_a = NO{}.visited_mm, "visited_deg"_a = NO{}.visited_deg,
      "per candidate pose (n, 4, 4): True when a pulse (m, 4, 4) lies within visited_mm of its centre with its "
      "handle (+y) within visited_deg (next_site ranks those after all others)");
  mp.def(
      "leading_vertices",
      [](const std::vector<double>& values, int leading, bool best_is_maximum) {
        return leading_vertices(values, best_is_maximum, leading).vertices;
      },
      "values"_a, "leading"_a = NO{}.leading, "best_is_maximum"_a = true,
      "the `leading` best vertices of a map (n_vertices,), best first (ties: lower index)");
}

}  // namespace cm::py_bindings
