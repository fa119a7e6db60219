#include "planning/weight_matrix_path.h"

#include <string>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm::planning {

LayeredPath weight_matrix_path(const std::vector<Eigen::MatrixXd>& weights, PathSolver solver) {
  std::vector<int> sizes = {1};
  for (size_t i = 0; i < weights.size(); ++i) {
    const std::string name = "weights[" + std::to_string(i) + "]";
    require_finite(weights[i], name);
    if (weights[i].rows() != sizes.back() || weights[i].cols() < 1)
      throw InputError(name + " must have shape (K_i, K_{i+1}), K_0 = 1, K_i >= 1");
    sizes.push_back(int(weights[i].cols()));
  }
  const EdgeWeight w = [&weights](int i, int a, int b) { return weights[size_t(i)](a, b); };
  return solve_layered_path(solver, sizes, w, w);
}

}  // namespace cm::planning
