#pragma once
// The hotspot of a map: its best vertex, and how many separate regions come within 5 % of it
// ([Matthaeus2008]'s "unique maximum" criterion, §4.5.3, Tables 4.1-4.4).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/triangle_mesh.h"

namespace cm::mapping {

struct Hotspot {
  std::string muscle, stat;
  int vertex = -1;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  double value = 0;
  int n_max_regions = 0;
};
CM_DESCRIBE(Hotspot, "the best vertex of one map (muscle, stat)", (muscle, "the map's layer (filled by map_hotspots)"),
            (stat, "the map's layer"), (vertex), (position_mm), (value),
            (n_max_regions,
             "connected components (over mesh edges) of the vertices within 5 % of the best value ([Matthaeus2008] "
             "§4.5.3): value >= best - 0.05 |best| for maxima, value <= best + 0.05 (max - min) for minima (CoG)"))

// best_is_maximum: false for maps whose best vertex is the minimum (CoG distance maps).
// Ties pick the lowest vertex index (deterministic). A map of zeros gives vertex 0, 1 region
// per connected component of the mesh.
Hotspot find_hotspot(const std::vector<double>& values, const TriangleMesh& mesh, bool best_is_maximum,
                     double within = 0.05);

// Connected components (over mesh edges) of the vertices v with in[v] != 0.
int count_regions(const std::vector<char>& in, const TriangleMesh& mesh);

}  // namespace cm::mapping
