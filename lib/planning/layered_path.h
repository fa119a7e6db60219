#pragma once
// Min-max paths through a layered graph ([Matthaeus2008] Sec. 3.4.3.3, Eqs. 3.21-3.25): layer 0 holds the start
// vertex, layer i > 0 the K(i) joint solutions of trajectory pose i; neighbouring layers are fully
// connected; the value of a path is its largest edge weight (rjm Eq. 3.10 / coc Eq. 3.18).
// Solvers: [Matthaeus2008]'s edge-deletion graph algorithm, a layered dynamic program, a best-first
// search evaluating edges lazily behind a lower bound, and greedy (Eqs. 3.19/3.20).
#include <functional>
#include <vector>

namespace cm::planning {

// Weight of the edge from vertex `from` of layer `layer` to vertex `to` of layer `layer + 1`.
using EdgeWeight = std::function<double(int layer, int from, int to)>;

struct LayeredPath {
  std::vector<int> vertex;   // vertex[i] = chosen vertex of layer i (vertex[0] = 0)
  double value = 0;          // max edge weight along the path
  long edges_evaluated = 0;  // how many edge weights the solver computed
};

// layer_sizes[0] must be 1; every size must be positive (callers report empty layers themselves).
// [Matthaeus2008] algorithm: sort all edges descending and delete each unless it is the last of its layer,
// removing orphaned vertices and their edges recursively; the remaining edges form an optimal path.
LayeredPath graph_algorithm_path(const std::vector<int>& layer_sizes, const EdgeWeight& weight);

// best[i+1][b] = min_a max(best[i][a], w(i, a, b)).
LayeredPath minmax_dp_path(const std::vector<int>& layer_sizes, const EdgeWeight& weight);

// Best-first (Dijkstra-type) bottleneck search that evaluates an edge only when its lower-bound key
// max(dist(from), lower_bound) comes first in the queue, and stops at the first settled vertex of the
// last layer. Exact (the same optimum as the DP) whenever lower_bound <= weight; edges whose bound is
// above the optimum are never evaluated. bound_is_weight: the bound is the weight itself (rjm), so
// no edge is evaluated twice.
LayeredPath minmax_path_lazy(const std::vector<int>& layer_sizes, const EdgeWeight& weight,
                             const EdgeWeight& lower_bound, bool bound_is_weight = false);

// Eqs. (3.19)/(3.20): from the current vertex always take the cheapest edge.
LayeredPath greedy_path(const std::vector<int>& layer_sizes, const EdgeWeight& weight);

// Max edge weight of a given path.
double path_value(const std::vector<int>& vertex, const EdgeWeight& weight);

}  // namespace cm::planning
