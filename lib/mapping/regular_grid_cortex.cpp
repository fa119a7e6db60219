#include "mapping/regular_grid_cortex.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/input_error.h"

namespace cm::mapping {

RegularGrid parse_regular_grid(const std::string& spec) {
  std::vector<double> v;
  std::stringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("--grid: '" + item + "' is not a number (expected xmin,xmax,ymin,ymax,zmin,zmax,spacing)");
    }
  }
  if (v.size() != 7)
    throw InputError("--grid: expected 7 numbers xmin,xmax,ymin,ymax,zmin,zmax,spacing, got " +
                     std::to_string(v.size()));
  RegularGrid g;
  g.spacing = v[6];
  if (!(g.spacing > 0)) throw InputError("--grid: spacing must be positive");
  g.min = {v[0], v[2], v[4]};
  int* n[3] = {&g.nx, &g.ny, &g.nz};
  for (int k = 0; k < 3; ++k) {
    if (!(v[2 * k + 1] >= v[2 * k])) throw InputError("--grid: each max must be >= its min");
    *n[k] = static_cast<int>(std::floor((v[2 * k + 1] - v[2 * k]) / g.spacing + 1e-9)) + 1;
  }
  if (double(g.nx) * g.ny * g.nz > 2e7) throw InputError("--grid: more than 2e7 points; use a coarser spacing");
  return g;
}

TriangleMesh regular_grid_cortex(const RegularGrid& g) {
  TriangleMesh m;
  const long n = static_cast<long>(g.nx) * g.ny * g.nz;
  m.vertices.resize(n, 3);
  m.normals = PointMatrix::Zero(n, 3);
  auto index = [&](int x, int y, int z) {
    return static_cast<int>(x + static_cast<long>(g.nx) * (y + static_cast<long>(g.ny) * z));
  };
  std::vector<Eigen::Vector3i> faces;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        int i = index(x, y, z);
        m.vertices.row(i) = (g.min + g.spacing * Eigen::Vector3d(x, y, z)).transpose();
        if (x + 1 < g.nx) faces.push_back({i, index(x + 1, y, z), index(x + 1, y, z)});
        if (y + 1 < g.ny) faces.push_back({i, index(x, y + 1, z), index(x, y + 1, z)});
        if (z + 1 < g.nz) faces.push_back({i, index(x, y, z + 1), index(x, y, z + 1)});
      }
  m.faces.resize(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f) m.faces.row(f) = faces[f].transpose();
  return m;
}

}  // namespace cm::mapping
