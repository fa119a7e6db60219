#pragma once
// What a mapping run writes: the cortex with one point-data array per map ("<muscle>_<stat>",
// plus field_mean / field_max when asked), and a summary JSON:
//   {"maps": [{"muscle": "APB", "stat": "kendall", "hotspot_vertex": 123,
//              "hotspot_mm": [x, y, z], "value": 0.81, "n_max_regions": 1}, ...],
//    "timing_s": {...}, "device": "...", "n_vertices": N, "n_pulses": n, ...}
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>
#include <vector>

#include "core/triangle_mesh.h"
#include "mapping/hotspot.h"
#include "mapping/motor_map.h"

namespace cm::mapping {

// Every per-vertex array of a layer, named for the .vtp and Python: "<muscle>_<stat>" (the map),
// "<muscle>_<stat>_<parameter>" (regression fits), "<muscle>_<stat>_pfwe" (permutations),
// "<muscle>_<stat>_region95" (bootstrap region mask, 1 inside; the number is the confidence in %).
std::vector<std::pair<std::string, std::vector<double>>> layer_arrays(const MapLayer& layer);

// The summary entry of one layer: muscle, stat, hotspot_vertex, hotspot_mm, value, n_max_regions,
// metrics; with a regression "parameters_at_hotspot"; with permutations "permutations" (n,
// fwe_threshold_05, hotspot_p_fwe); with bootstrap "bootstrap" (the HotspotRegion).
nlohmann::ordered_json layer_summary_json(const MapLayer& layer, const Hotspot& hotspot, std::uint64_t seed);

// One hotspot per layer, in layer order.
std::vector<Hotspot> map_hotspots(const MotorMap& map, const TriangleMesh& cortex);

void write_map_vtp(const std::string& path, const TriangleMesh& cortex, const MotorMap& map);

// The summary as JSON text; `extra` entries (already JSON) are added at the top level.
std::string map_summary_json(const MotorMap& map, const std::vector<Hotspot>& hotspots, size_t n_vertices,
                             size_t n_pulses, const std::vector<std::pair<std::string, std::string>>& extra = {},
                             std::uint64_t seed = 1);

}  // namespace cm::mapping
