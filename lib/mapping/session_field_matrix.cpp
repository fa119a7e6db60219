#include "mapping/session_field_matrix.h"

#include <memory>

#include "core/input_error.h"
#include "field/sampled_grid.h"

namespace cm::mapping {

Eigen::MatrixXd session_field_matrix(const PointMatrix& vertices, const PointMatrix& normals,
                                     const std::vector<Eigen::Matrix4d>& poses, std::vector<double> didt,
                                     const coil::Coil& coil, const MapOptions& options) {
  if (normals.rows() != vertices.rows()) throw InputError("normals must match vertices");
  if (didt.empty()) didt.assign(poses.size(), field::FieldRequest{}.didt);
  if (didt.size() != poses.size()) throw InputError("didt needs one value per pose");
  std::unique_ptr<field::SampledGrid> grid;
  if (options.field == FieldMode::Grid)
    grid = std::make_unique<field::SampledGrid>(field::sample_coil_grid(
        coil, mapping_grid_spec(vertices, poses, options.grid_spacing), field::Quantity::E, field::Device::Cpu));
  const FieldMatrixInput in{&coil, grid.get(), poses, didt, options.quantity, {}, options.far_field};
  Eigen::MatrixXd X(vertices.rows(), Eigen::Index(poses.size()));  // column-major = pulse-major
  field_matrix_cpu(in, vertices, normals, X.data());
  return X;
}

}  // namespace cm::mapping
