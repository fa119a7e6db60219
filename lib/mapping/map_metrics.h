#pragma once
// Size and position of a map (NeuroMeasure-style map metrics, issue 14): with g the map's
// goodness (the value for maximum-is-best maps, 1 - value for CoG distance maps) and
// S = {v : g_v >= fraction * max g} (empty when max g <= 0):
//   area_mm2       sum of the vertex areas (a third of each adjacent face) over S
//   volume         sum over S of area_v * g_v (mm^2 x the map's unit)
//   cog_mm         centre of gravity of the map over S, sum area_v g_v p_v / sum area_v g_v
//   n_regions      connected components of S over mesh edges
//   hotspot_to_cog_mm  distance from the best vertex to cog_mm
// A map whose goodness is nowhere positive (e.g. the zero map of constant responses) gives zeros.
#include <Eigen/Dense>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/triangle_mesh.h"

namespace cm::mapping {

struct MapMetrics {
  double fraction = 0.5;
  double area_mm2 = 0, volume = 0;
  Eigen::Vector3d cog_mm = Eigen::Vector3d::Zero();
  int n_regions = 0;
  double hotspot_to_cog_mm = 0;
};
nlohmann::json to_json(const MapMetrics& m);

// hotspot_vertex: the map's best vertex (find_hotspot). fraction in (0, 1].
MapMetrics map_metrics(const std::vector<double>& values, const TriangleMesh& mesh, bool best_is_maximum,
                       int hotspot_vertex, double fraction = 0.5);

}  // namespace cm::mapping
