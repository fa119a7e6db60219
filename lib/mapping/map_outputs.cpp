#include "mapping/map_outputs.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/json_eigen.h"

#include "core/output_files.h"
#include "io/vtp_file.h"

namespace cm::mapping {

std::vector<Hotspot> map_hotspots(const MotorMap& map, const TriangleMesh& cortex) {
  std::vector<Hotspot> h;
  for (const auto& layer : map.layers) {
    h.push_back(find_hotspot(layer.values, cortex, stats::hotspot_is_maximum(layer.statistic)));
    h.back().muscle = layer.muscle;
    h.back().stat = stats::statistic_name(layer.statistic);
  }
  return h;
}

MapResult run_map(const TriangleMesh& cortex, const StimulationRecords& records, const coil::Coil& coil,
                  const MapOptions& options) {
  MapResult r;
  r.map = compute_motor_map(cortex, records, coil, options);
  r.hotspots = map_hotspots(r.map, cortex);
  r.n_vertices = size_t(cortex.vertices.rows());
  r.n_pulses = records.poses.size() + r.map.artificial.poses.size();  // artificial zeros are pulses too
  r.options = options;
  return r;
}

std::vector<stats::Statistic> parse_statistics(const std::string& list) {
  if (list == "all") return stats::all_statistics();
  std::vector<stats::Statistic> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(stats::parse_statistic(item));
  if (out.empty())
    throw InputError(
        "--stat: expected kendall, pearson, ratio, nmi, cog, r2-linear, r2-exp, r2-sigmoid, all or a comma list");
  return out;
}

std::vector<std::pair<std::string, std::vector<double>>> layer_arrays(const MapLayer& layer) {
  const std::string name = layer_name(layer);
  std::vector<std::pair<std::string, std::vector<double>>> a{{name, layer.values}};
  for (size_t k = 0; k < layer.parameter_names.size(); ++k)
    a.push_back({name + "_" + layer.parameter_names[k], layer.parameters[k]});
  if (!layer.p_fwe.empty()) a.push_back({name + "_pfwe", layer.p_fwe});
  if (!layer.region.mask.empty()) a.push_back({region_array_name(name, layer.region.confidence), layer.region.mask});
  return a;
}

std::string region_array_name(const std::string& layer, double confidence) {
  return layer + "_region" + std::to_string(std::lround(100 * confidence));
}

nlohmann::json layer_summary_json(const MapLayer& layer, const Hotspot& h, std::uint64_t seed) {
  nlohmann::json e = h;
  e["metrics"] = to_json(layer.metrics);
  if (!layer.parameter_names.empty() && h.vertex >= 0) {
    nlohmann::json p;
    for (size_t k = 0; k < layer.parameter_names.size(); ++k)
      p[layer.parameter_names[k]] = layer.parameters[k][h.vertex];
    e["parameters_at_hotspot"] = p;
  }
  if (!layer.null_maxima.empty()) {
    e["permutations"] = {{"n", layer.null_maxima.size()},
                         {"seed", seed},
                         {"fwe_threshold_05", fwe_threshold(layer.null_maxima, 0.05)},
                         {"hotspot_p_fwe", h.vertex >= 0 ? layer.p_fwe[h.vertex] : 1.0},
                         {"n_significant_05",
                          std::count_if(layer.p_fwe.begin(), layer.p_fwe.end(), [](double q) { return q <= 0.05; })}};
  }
  if (!layer.region.mask.empty()) {
    e["bootstrap"] = to_json(layer.region);
    e["bootstrap"]["seed"] = seed;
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

void to_json(nlohmann::json& j, const Hotspot& h) {
  j = {{"muscle", h.muscle},          {"stat", h.stat},   {"hotspot_vertex", h.vertex},
       {"hotspot_mm", h.position_mm}, {"value", h.value}, {"n_max_regions", h.n_max_regions}};
}

void to_json(nlohmann::json& j, const MapResult& r) {
  nlohmann::json maps = nlohmann::json::array();
  for (size_t k = 0; k < r.hotspots.size(); ++k)
    maps.push_back(layer_summary_json(r.map.layers[k], r.hotspots[k], r.options.seed));
  j = {{"maps", maps},
       {"timing_s", r.map.timing_s},
       {"device", r.map.device},
       {"n_vertices", r.n_vertices},
       {"n_pulses", r.n_pulses},
       {"warnings", r.map.warnings},
       {"field", field_mode_name(r.options.field)},
       {"quantity", field_quantity_name(r.options.quantity)},
       {"response_kind", stats::response_kind_name(r.options.kind)},
       {"no_response_value", r.options.no_response_value},
       {"head_model", r.options.head_model}};
  if (r.map.grid_nodes > 0) j["grid"] = {{"nodes", r.map.grid_nodes}, {"spacing_mm", r.map.grid_spacing_mm}};
  // [Matthaeus2008] §4.5.3.1-2: the artificial zero sites (also counted in n_pulses).
  const ArtificialZeros& a = r.map.artificial;
  nlohmann::json positions = nlohmann::json::array();
  for (const auto& T : a.poses) positions.push_back(Eigen::Vector3d(T.block<3, 1>(0, 3)));
  j["artificial_zeros"] = {{"count", a.poses.size()},
                           {"radius_mm", a.radius_mm},
                           {"value", a.value},
                           {"sphere_centre_mm", a.sphere_centre},
                           {"sphere_radius_mm", a.sphere_radius},
                           {"positions_mm", positions}};
}

}  // namespace cm::mapping
