#pragma once
// The option tables (core/option_table.h) of the mapping option structs: MapOptions (`corticomap map`
// and mapping.map), NextSiteOptions (`next-site`) and MappingSimulation (`simulate mapping`). Here
// rather than next to the structs because the statistics list parses with map_outputs.h's
// parse_statistics.
#include <string>
#include <vector>

#include "core/option_table.h"
#include "mapping/map_outputs.h"
#include "mapping/motor_map.h"
#include "mapping/next_site.h"
#include "mapping/simulate_mapping.h"

namespace cm::mapping {

// Its options but the head model (field::HeadModel, the head-model options of field.efield).
inline auto options(const MapOptions*) {
  using O = MapOptions;
  return option_table<O>(
      "MapOptions",
      custom<O, NameList>(
          "stat",
          [](const O& o) {
            std::vector<std::string> names;
            for (auto s : o.statistics) names.push_back(stats::statistic_name(s));
            return NameList(names);
          },
          [](O& o, const NameList& list) {
            o.statistics.clear();
            for (const auto& s : names_of(list))
              for (auto x : parse_statistics(s)) o.statistics.push_back(x);
          },
          "kendall|pearson|ratio|nmi|cog|r2-linear|r2-exp|r2-sigmoid, all (the first five) or a comma list (Python: a "
          "list too); r2-*: R^2 of per-vertex pyNIBS fits, with the fitted parameters as <muscle>_<stat>_<param> "
          "arrays"),
      choice("quantity", &O::quantity, parse_field_quantity, field_quantity_name,
             "field quantity: magnitude|normal|tangential"),
      choice("field", &O::field, parse_field_mode, field_mode_name,
             "grid (1.5 mm trilinear table of the coil, exact outside it) or exact"),
      option("grid_spacing", &O::grid_spacing, "spacing (mm) of the coil's field table for field grid"),
      choice("far_field", &O::far_field, parse_far_field, far_field_name,
             "rings of the exact field: multipole (coaxial windings by their multipole sum where the point is >= 1.5 x "
             "their largest radius away, to working precision) or direct (every ring's closed form)"),
      choice("response_kind", &O::kind, stats::parse_response_kind, stats::response_kind_name,
             "amplitude (MEP) or threshold (|tau|, |rho|)"),
      choice("device", &O::device, field::parse_device, field::device_name, "auto|cpu|opencl"),
      option("field_summary", &O::field_summary, "also write field_mean and field_max arrays"),
      option("no_response_value", &O::no_response_value,
             "threshold data: responses at or above this (%MSO) are non-responders (CoG Eq. 4.18, artificial zeros)"),
      option("artificial_zeros", &O::artificial_zeros,
             "add N artificial sites far from the stimulated region with response 0 (amplitude) or the no-response "
             "value (threshold), [Matthaeus2008] 4.5.3.1-2"),
      option("artificial_radius", &O::artificial_radius,
             "geodesic distance (mm) of the artificial sites' ring from the centre of the stimulated region"),
      option("permutations", &O::permutations,
             "N > 0: permute the responses N times; max-statistic FWE-corrected p map <muscle>_<stat>_pfwe (typical "
             "1000)"),
      option("bootstrap", &O::bootstrap,
             "B > 0: resample the pulses B times; hotspot confidence region <muscle>_<stat>_region95 and its "
             "area/extent in the summary"),
      option("seed", &O::seed, "seed of permutations and bootstrap"),
      option("confidence", &O::confidence, "of the bootstrap hotspot region"),
      option("metric_fraction", &O::metric_fraction,
             "map metrics (summary): area, volume, CoG and regions of the part of the map >= this fraction of its "
             "maximum"),
      option("permutation_slice", &O::permutation_slice,
             "(begin, end): one shard of the seeded permutations, end -1: to the last (corticomap.study_map joins "
             "them)")
          .cli(""),
      option("bootstrap_slice", &O::bootstrap_slice, "(begin, end): one shard of the seeded bootstrap resamples")
          .cli(""));
}

// Its own options; the map of the pulses so far takes MapOptions (one stat).
inline auto options(const NextSiteOptions*) {
  using O = NextSiteOptions;
  return option_table<O>(
      "NextSiteOptions", option("muscle", &O::muscle, "response column (default: the first)"),
      option("count", &O::count, "number of poses returned, best first"),
      option("leading", &O::leading,
             "leading candidates: the map's best N vertices and those tied with them (without bootstrap)"),
      option("visited_mm", &O::visited_mm,
             "a candidate with a pulse so far within this distance (mm) of its centre ..."),
      option("visited_deg", &O::visited_deg,
             "... and its handle within this angle (deg) ranks after all others (0 mm: off)"),
      nest(&O::map));
}

// Its options but the hotspot vertex (an argument; the CLI's --hotspot-vertex / --hotspot-mm).
inline auto options(const MappingSimulation*) {
  using S = MappingSimulation;
  return option_table<S>(
      "MappingSimulation", option("n", &S::n_pulses, "number of pulses"), option("seed", &S::seed, "random seed"),
      option("noise", &S::noise, "sigma of the multiplicative log-normal response noise"),
      option("spread", &S::spread, "radius (mm) of the stimulated scalp area"),
      option("yaw_jitter", &S::yaw_jitter, "uniform yaw jitter (degrees) about the handle direction"),
      option("handle_angle", &S::handle_angle, "degrees between handle and the posterior midline direction").cli(""),
      option("mep_max", &S::mep_max, "largest MEP (mV)").cli(""),
      option("muscle", &S::muscle, "name of the response column"),
      option("didt", &S::didt, "dI/dt (A/s) of every pulse"),
      choice("quantity", &S::quantity, parse_field_quantity, field_quantity_name,
             "field quantity: magnitude|normal|tangential")
          .cli(""));
}

}  // namespace cm::mapping
