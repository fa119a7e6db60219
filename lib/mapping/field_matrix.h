#pragma once
// The mapping field matrix ([Matthaeus2008] §4.2, Eq. 4.1): x_i(p), the field quantity of pulse i at
// cortex vertex p, for chunks of vertices, PULSE-MAJOR (X[i * V + v]), on the CPU (double). The
// OpenCL variant, which keeps the chunk on the device for the statistics kernels, is internal to
// the mapping engine (mapping/internal/field_matrix_source.h).
#include <string>
#include <vector>

#include "coil/coil.h"
#include "core/point_matrix.h"
#include "field/field_request.h"
#include "field/head_model.h"
#include "field/sampled_grid.h"

namespace cm::mapping {

enum class FieldQuantity { Magnitude, Normal, Tangential };
// exact: the coil's elements for every entry; grid: trilinear in the coil's tabulated A.
enum class FieldMode { Exact, Grid };

// How the exact field (FieldMode::Exact, and points outside the grid) evaluates rings: multipole: each
// group of coaxial rings (one wing's windings) by its exterior multipole sum, to working precision,
// where the point is at least 1.5 times the group's largest radius from its centre, elsewhere every
// ring's closed form (kernels/ring_multipole.h); direct: every ring's closed form everywhere (the path
// before issue 17, kept for comparison). Segments and dipoles are the same in both.
enum class FarField { Multipole, Direct };

FieldQuantity parse_field_quantity(const std::string& s);  // magnitude | normal | tangential
std::string field_quantity_name(FieldQuantity q);
FieldMode parse_field_mode(const std::string& s);  // exact | grid
std::string field_mode_name(FieldMode m);
FarField parse_far_field(const std::string& s);  // multipole | direct
std::string far_field_name(FarField f);

// The grid a mapping run tabulates: the box that all vertices occupy in the coil frames of all
// pulses, limited to |x|, |y| <= 150 mm and 0 <= z <= 200 mm (points outside get the exact field),
// with `spacing` mm, coarsened until it has at most max_nodes nodes.
field::GridSpec mapping_grid_spec(const PointsRef& vertices, const std::vector<Eigen::Matrix4d>& poses,
                                  double spacing = 1.5, double max_nodes = 8e6);

struct FieldMatrixInput {
  const coil::Coil* coil = nullptr;
  const field::SampledGrid* grid = nullptr;  // null: exact
  std::vector<Eigen::Matrix4d> poses;        // ^M T_C per pulse
  std::vector<double> didt;                  // A/s per pulse
  FieldQuantity quantity = FieldQuantity::Magnitude;
  std::vector<field::Sphere> spheres;        // per pulse for the sphere model (exact only); empty: air
  FarField far_field = FarField::Multipole;  // in air (the sphere model evaluates every ring)
};

// Fills X (n_pulses * n_vertices doubles, pulse-major) for the given vertices and unit normals.
void field_matrix_cpu(const FieldMatrixInput& in, const PointsRef& vertices, const PointsRef& normals, double* X);

}  // namespace cm::mapping
