#pragma once
// The field matrix of a whole session as one call ([Matthaeus2008] Eq. 4.1): x_i(p), the field quantity of
// pulse i at cortex vertex p, on the CPU (double), the field exact or from the grid a map tabulates.
#include <Eigen/Dense>
#include <vector>

#include "coil/coil.h"
#include "core/point_matrix.h"
#include "mapping/motor_map.h"

namespace cm::mapping {

// vertices and unit normals (N x 3, mm), coil poses ^M T_C and dI/dt (A/s) per pulse (empty: 1e6 each, 1 A/us);
// options' quantity, field (grid: sampled on the CPU over mapping_grid_spec with options.grid_spacing),
// far_field. Returns the (N, n_pulses) matrix. Throws cm::InputError naming normals or didt when their sizes
// differ from the vertices' or the poses'.
Eigen::MatrixXd session_field_matrix(const PointMatrix& vertices, const PointMatrix& normals,
                                     const std::vector<Eigen::Matrix4d>& poses, std::vector<double> didt,
                                     const coil::Coil& coil, const MapOptions& options);

}  // namespace cm::mapping
