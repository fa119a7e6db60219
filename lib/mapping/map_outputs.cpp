#include "mapping/map_outputs.h"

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
  if (out.empty()) throw InputError("--stat: expected kendall, pearson, ratio, nmi, cog, all or a comma list");
  return out;
}

void write_map_vtp(const std::string& path, const TriangleMesh& cortex, const MotorMap& map) {
  io::PointArrays arrays;
  for (const auto& layer : map.layers) arrays[layer_name(layer)] = layer.values;
  if (!map.field_mean.empty()) {
    arrays["field_mean"] = map.field_mean;
    arrays["field_max"] = map.field_max;
  }
  io::write_vtp(path, cortex, arrays);
}

void to_json(nlohmann::json& j, const Hotspot& h) {
  j = {{"muscle", h.muscle},   {"stat", h.stat},   {"hotspot_vertex", h.vertex}, {"hotspot_mm", h.position_mm},
       {"value", h.value}, {"n_max_regions", h.n_max_regions}};
}

void to_json(nlohmann::json& j, const MapResult& r) {
  j = {{"maps", r.hotspots},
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
