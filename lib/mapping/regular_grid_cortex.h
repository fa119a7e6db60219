#pragma once
// Mapping without a surface ([Matthaeus2008] §4.5.2.1): the statistic on a regular 3-D grid of points.
// The grid becomes a "mesh" whose vertices are the grid points (x fastest, as NIfTI stores
// voxels) and whose faces are degenerate triangles (a, b, b) along the grid's 6-neighbour edges,
// so hotspot regions are counted with the same connectivity code as on surfaces. Normals are
// zero: only the field magnitude can be mapped on a grid.
#include <Eigen/Dense>
#include <string>

#include "core/triangle_mesh.h"

namespace cm::mapping {

struct RegularGrid {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  double spacing = 1;
  int nx = 0, ny = 0, nz = 0;
};

// "xmin,xmax,ymin,ymax,zmin,zmax,spacing" in mm; throws InputError naming what is wrong.
RegularGrid parse_regular_grid(const std::string& spec);

TriangleMesh regular_grid_cortex(const RegularGrid& grid);

}  // namespace cm::mapping
