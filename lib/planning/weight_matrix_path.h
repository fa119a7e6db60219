#pragma once
// The min-max path of layered_path.h through explicit layer-to-layer weight matrices: weights[i], of
// shape (K_i, K_{i+1}), holds the weights of the edges from layer i to layer i + 1; K_0 = 1 (the
// start vertex). For precomputed weights (tests, studies, Python's layered_minmax_path); the path
// planner (path_planning.h) evaluates its weights lazily instead. The weight is also the solver's
// lower bound. Throws InputError naming weights[i] when a matrix holds a non-finite value, has no
// columns, or its rows are not the previous matrix's columns.
#include <Eigen/Core>
#include <vector>

#include "planning/layered_path.h"
#include "planning/path_planning.h"

namespace cm::planning {

LayeredPath weight_matrix_path(const std::vector<Eigen::MatrixXd>& weights, PathSolver solver = PathSolver::optimal);

}  // namespace cm::planning
