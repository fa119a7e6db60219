#pragma once
// Automated regular grids of coil targets, [Matthaeus2008] Sec. 5.1.1 method 3 and Fig. 5.2. Input: a base
// target (TargetSpec, Sec. 3.4.1), spacings s_x, s_y (mm) and extents (numbers of columns/rows)
// x+, x-, y+, y-. The grid points g_ij = ^I T_C^base (i s_x, j s_y, 0), i = -x-..x+, j = -y-..y+,
// lie in the x-y plane of the base coil pose; each is projected to the head by a ray along the base
// pose's +z (into the head), cast from 500 mm behind the plane so that points inside a concave
// head still find the outer surface (Projection::ray), or taken to its closest head point as in
// [Matthaeus2008]'s text (Projection::closest). Each projected point h_ij becomes a target with the base's
// distance d_C and yaw gamma (shifts are not repeated: they already moved the base pose, so grid
// point (0, 0) is the base origin). Units mm and degrees; poses in image coordinates.
// A ray that misses the head throws cm::InputError naming the grid point.
#include <array>
#include <vector>

#include "planning/coil_target.h"

namespace cm::planning {

enum class GridProjection { ray, closest };
// "ray", "closest"; parse throws InputError listing the choices.
GridProjection parse_grid_projection(const std::string& name);
const char* grid_projection_name(GridProjection p);

struct GridSpec {
  double spacing_x_mm = 10, spacing_y_mm = 10;
  int x_plus = 1, x_minus = 1, y_plus = 1, y_minus = 1;  // a 3 x 3 grid by default
  GridProjection projection = GridProjection::ray;
};

struct GridTarget {
  int i = 0, j = 0;
  Eigen::Vector3d grid_point{0, 0, 0};
  CoilTarget target;
};
CM_DESCRIBE(GridTarget, "one target of a grid", (i, "column (x) index, 0 = base"), (j, "row (y) index, 0 = base"),
            (grid_point, "g_ij (mm)"), (target, "the CoilTarget at h_ij = target.surface_point"))

struct TargetGrid {
  CoilTarget base;
  std::vector<GridTarget> targets;
};
CM_DESCRIBE(TargetGrid, "targets projected from the base pose's x-y plane ([Matthaeus2008] Sec. 5.1.1)",
            (base, "the CoilTarget at the marked point"),
            (targets, "GridTargets, row-major: j from -y- to y+, then i from -x- to x+"),
            (poses, column(&TargetGrid::targets, [](const GridTarget& t) { return t.target.pose; }), "(n, 4, 4)"),
            (indices,
             column(&TargetGrid::targets,
                    [](const GridTarget& t) {
                      return std::array{t.i, t.j};
                    }),
             "(i, j) per target"),
            (grid_points, column(&TargetGrid::targets, &GridTarget::grid_point), "(n, 3)"),
            (surface_points, column(&TargetGrid::targets, [](const GridTarget& t) { return t.target.surface_point; }),
             "(n, 3)"),
            (normals, column(&TargetGrid::targets, [](const GridTarget& t) { return t.target.normal; }), "(n, 3)"))

TargetGrid target_grid(const headsurface::HeadSurface& head, const TargetSpec& base, const GridSpec& grid,
                       const TargetFrame& frame = {});

}  // namespace cm::planning
