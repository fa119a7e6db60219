#include "mapping/map_outputs.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/output_files.h"
#include "io/vtp_file.h"

namespace cm::mapping {

std::vector<Hotspot> map_hotspots(const MotorMap& map, const TriangleMesh& cortex) {
  std::vector<Hotspot> h;
  for (const auto& layer : map.layers)
    h.push_back(find_hotspot(layer.values, cortex, stats::hotspot_is_maximum(layer.statistic)));
  return h;
}

std::vector<std::pair<std::string, std::vector<double>>> layer_arrays(const MapLayer& layer) {
  const std::string name = layer_name(layer);
  std::vector<std::pair<std::string, std::vector<double>>> a{{name, layer.values}};
  for (size_t k = 0; k < layer.parameter_names.size(); ++k)
    a.push_back({name + "_" + layer.parameter_names[k], layer.parameters[k]});
  if (!layer.p_fwe.empty()) a.push_back({name + "_pfwe", layer.p_fwe});
  if (!layer.region.mask.empty())
    a.push_back({name + "_region" + std::to_string(static_cast<int>(std::lround(100 * layer.region.confidence))),
                 layer.region.mask});
  return a;
}

nlohmann::ordered_json layer_summary_json(const MapLayer& layer, const Hotspot& h, std::uint64_t seed) {
  nlohmann::ordered_json e;
  e["muscle"] = layer.muscle;
  e["stat"] = stats::statistic_name(layer.statistic);
  e["hotspot_vertex"] = h.vertex;
  e["hotspot_mm"] = {h.position_mm.x(), h.position_mm.y(), h.position_mm.z()};
  e["value"] = h.value;
  e["n_max_regions"] = h.n_max_regions;
  e["metrics"] = to_json(layer.metrics);
  if (!layer.parameter_names.empty() && h.vertex >= 0) {
    nlohmann::ordered_json p;
    for (size_t k = 0; k < layer.parameter_names.size(); ++k) p[layer.parameter_names[k]] = layer.parameters[k][h.vertex];
    e["parameters_at_hotspot"] = p;
  }
  if (!layer.null_maxima.empty()) {
    nlohmann::ordered_json p;
    p["n"] = layer.null_maxima.size();
    p["seed"] = seed;
    p["fwe_threshold_05"] = fwe_threshold(layer.null_maxima, 0.05);
    p["hotspot_p_fwe"] = h.vertex >= 0 ? layer.p_fwe[h.vertex] : 1.0;
    p["n_significant_05"] = std::count_if(layer.p_fwe.begin(), layer.p_fwe.end(), [](double q) { return q <= 0.05; });
    e["permutations"] = p;
  }
  if (!layer.region.mask.empty()) {
    nlohmann::ordered_json b = to_json(layer.region);
    b["seed"] = seed;
    e["bootstrap"] = b;
  }
  return e;
}

void write_map_vtp(const std::string& path, const TriangleMesh& cortex, const MotorMap& map) {
  io::PointArrays arrays;
  for (const auto& layer : map.layers)
    for (auto& [name, values] : layer_arrays(layer)) arrays[name] = values;
  if (!map.field_mean.empty()) {
    arrays["field_mean"] = map.field_mean;
    arrays["field_max"] = map.field_max;
  }
  io::write_vtp(path, cortex, arrays);
}

std::string map_summary_json(const MotorMap& map, const std::vector<Hotspot>& hotspots, size_t n_vertices,
                             size_t n_pulses, const std::vector<std::pair<std::string, std::string>>& extra,
                             std::uint64_t seed) {
  nlohmann::ordered_json j;
  j["maps"] = nlohmann::json::array();
  for (size_t k = 0; k < map.layers.size(); ++k) j["maps"].push_back(layer_summary_json(map.layers[k], hotspots[k], seed));
  j["timing_s"] = map.timing_s;
  if (map.grid_nodes > 0) j["grid"] = {{"nodes", map.grid_nodes}, {"spacing_mm", map.grid_spacing_mm}};
  j["device"] = map.device;
  j["n_vertices"] = n_vertices;
  j["n_pulses"] = n_pulses;
  j["warnings"] = map.warnings;
  // [Matthaeus2008] §4.5.3.1-2: the artificial zero sites (also counted in n_pulses).
  nlohmann::ordered_json a;
  a["count"] = map.artificial.poses.size();
  a["radius_mm"] = map.artificial.radius_mm;
  a["value"] = map.artificial.value;
  a["sphere_centre_mm"] = {map.artificial.sphere_centre.x(), map.artificial.sphere_centre.y(),
                           map.artificial.sphere_centre.z()};
  a["sphere_radius_mm"] = map.artificial.sphere_radius;
  a["positions_mm"] = nlohmann::json::array();
  for (const auto& T : map.artificial.poses) a["positions_mm"].push_back({T(0, 3), T(1, 3), T(2, 3)});
  j["artificial_zeros"] = a;
  for (const auto& [k, v] : extra) j[k] = nlohmann::json::parse(v);
  return j.dump(2) + "\n";
}

}  // namespace cm::mapping
