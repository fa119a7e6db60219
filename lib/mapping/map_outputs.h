#pragma once
// What a mapping run gives and writes: the map with one hotspot per layer (MapResult), the
// cortex with one point-data array per map ("<muscle>_<stat>", plus field_mean / field_max when
// asked), and the summary JSON, MapResult's one to_json (CLI --summary, Python to_dict()):
//   {"maps": [{"muscle": "APB", "stat": "kendall", "hotspot_vertex": 123,
//              "hotspot_mm": [x, y, z], "value": 0.81, "n_max_regions": 1, "metrics": {...},
//              "parameters_at_hotspot": {...} (r2-*), "permutations": {...}, "bootstrap": {...}}, ...],
//    "timing_s": {...}, "device": "...", "n_vertices": N, "n_pulses": n, "warnings": [...],
//    "field": "grid", "quantity": "magnitude", "response_kind": "amplitude", "no_response_value": 111,
//    "head_model": {"kind": "air", ...},
//    "artificial_zeros": {"count", "radius_mm", "value", "sphere_centre_mm", "sphere_radius_mm",
//                         "positions_mm"}}; n_pulses counts the artificial zero sites.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/triangle_mesh.h"
#include "mapping/hotspot.h"
#include "mapping/motor_map.h"

namespace cm::mapping {

struct MapResult {
  MotorMap map;
  std::vector<Hotspot> hotspots;
  size_t n_vertices = 0, n_pulses = 0;
  MapOptions options;  // what the run used
};

// compute_motor_map + one hotspot per layer.
MapResult run_map(const TriangleMesh& cortex, const StimulationRecords& records, const coil::Coil& coil,
                  const MapOptions& options);

// One hotspot per layer, in layer order (muscle and stat filled in).
std::vector<Hotspot> map_hotspots(const MotorMap& map, const TriangleMesh& cortex);

// Every per-vertex array of a layer, named for the .vtp and Python: "<muscle>_<stat>" (the map),
// "<muscle>_<stat>_<parameter>" (regression fits), "<muscle>_<stat>_pfwe" (permutations),
// "<muscle>_<stat>_region95" (bootstrap region mask, 1 inside; the number is the confidence in %).
std::vector<std::pair<std::string, std::vector<double>>> layer_arrays(const MapLayer& layer);

// The name of a layer's bootstrap region mask: "<layer>_region<confidence in %, rounded>", e.g.
// ("APB_kendall", 0.95) -> "APB_kendall_region95" (layer_arrays, and corticomap.study_map's joined shards).
std::string region_array_name(const std::string& layer, double confidence);

// The summary entry of one layer: the hotspot's keys, "metrics"; with a regression
// "parameters_at_hotspot"; with permutations "permutations" (n, seed, fwe_threshold_05,
// hotspot_p_fwe, n_significant_05); with bootstrap "bootstrap" (the HotspotRegion and seed).
nlohmann::json layer_summary_json(const MapLayer& layer, const Hotspot& hotspot, std::uint64_t seed);

void write_map_vtp(const std::string& path, const TriangleMesh& cortex, const MotorMap& map);

// "kendall", "kendall,pearson", ... or "all"; throws InputError naming the choices.
std::vector<stats::Statistic> parse_statistics(const std::string& list);

void to_json(nlohmann::json& j, const Hotspot& h);
void to_json(nlohmann::json& j, const MapResult& r);

// {layer name: layer.*member} of the layers whose member is not empty.
template <class V>
std::map<std::string, V> per_layer(const MotorMap& map, V MapLayer::*member) {
  std::map<std::string, V> out;
  for (const auto& l : map.layers)
    if (!(l.*member).empty()) out[layer_name(l)] = l.*member;
  return out;
}

// Every array of layer_arrays for every layer: {name: (n_vertices,)}.
inline std::map<std::string, Eigen::VectorXd> map_arrays(const MapResult& r) {
  std::map<std::string, Eigen::VectorXd> maps;
  for (const auto& l : r.map.layers)
    for (const auto& [name, v] : layer_arrays(l))
      maps[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  return maps;
}

CM_DESCRIBE(
    MapResult, "a mapping run; to_dict() is the CLI's summary JSON",
    (maps, map_arrays,
     "{'<muscle>_<stat>': (n_vertices,) array}, with '<muscle>_<stat>_<parameter>' (r2-*), '_pfwe' (permutations), "
     "'_region95' (bootstrap mask)"),
    (hotspots, "one Hotspot per map, in map order"), (n_vertices), (n_pulses, "the artificial zero sites included"),
    (
        null_maxima, [](const MapResult& r) { return per_layer(r.map, &MapLayer::null_maxima); },
        "with permutations {'<muscle>_<stat>': the map maximum under each permutation (sorted ascending)}"),
    (
        bootstrap_hotspots, [](const MapResult& r) { return per_layer(r.map, &MapLayer::bootstrap_hotspots); },
        "with bootstrap {'<muscle>_<stat>': the hotspot vertex of each resampled map}"),
    (
        timing_s, [](const MapResult& r) { return r.map.timing_s; },
        "seconds: grid_tabulation, field_and_statistics, total"),
    (
        warnings, [](const MapResult& r) { return r.map.warnings; }, "constant responses etc."),
    (
        device, [](const MapResult& r) { return r.map.device; }, "'opencl: <name>' or 'cpu'"),
    (
        field_mean, [](const MapResult& r) { return r.map.field_mean; }, "with field_summary (V/m or the quantity)"),
    (
        field_max, [](const MapResult& r) { return r.map.field_max; }, "with field_summary"),
    (
        artificial_zeros, [](const MapResult& r) { return r.map.artificial; }, "the ArtificialZeros added"))

}  // namespace cm::mapping
