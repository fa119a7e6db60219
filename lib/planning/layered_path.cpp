#include "planning/layered_path.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace cm::planning {

namespace {
void check_sizes(const std::vector<int>& sizes) {
  if (sizes.empty() || sizes[0] != 1) throw std::invalid_argument("layered path: layer 0 must hold one vertex");
  for (int s : sizes)
    if (s <= 0) throw std::invalid_argument("layered path: empty layer");
}

// Vertex ids: offset[i] + k.
std::vector<int> offsets_of(const std::vector<int>& sizes) {
  std::vector<int> off(sizes.size() + 1, 0);
  for (size_t i = 0; i < sizes.size(); ++i) off[i + 1] = off[i] + sizes[i];
  return off;
}

// The edge-deletion state of the [Matthaeus2008] algorithm (Graph.findOptPath, Edge.delete,
// Vertex.deleteBackward / deleteForward) on index arrays instead of linked lists.
struct DeletionGraph {
  std::vector<int> from, to, layer;  // per edge (global vertex ids)
  std::vector<double> value;
  std::vector<char> alive;
  std::vector<std::vector<int>> in, out;  // edge ids per vertex
  std::vector<int> n_in, n_out, per_layer;

  void delete_edge(int e) {
    if (!alive[e]) return;
    alive[e] = 0;
    --per_layer[layer[e]];
    if (--n_out[from[e]] == 0) delete_backward(from[e]);
    if (--n_in[to[e]] == 0) delete_forward(to[e]);
  }
  // A vertex without outgoing edges is a dead end: remove the edges that lead to it.
  void delete_backward(int v) {
    for (int e : in[v]) delete_edge(e);
  }
  // A vertex without incoming edges cannot be reached: remove the edges that leave it.
  void delete_forward(int v) {
    for (int e : out[v]) delete_edge(e);
  }
};
}  // namespace

double path_value(const std::vector<int>& vertex, const EdgeWeight& weight) {
  double v = 0;
  for (size_t i = 0; i + 1 < vertex.size(); ++i) v = std::max(v, weight(static_cast<int>(i), vertex[i], vertex[i + 1]));
  return v;
}

LayeredPath graph_algorithm_path(const std::vector<int>& sizes, const EdgeWeight& weight) {
  check_sizes(sizes);
  const int L = static_cast<int>(sizes.size());
  LayeredPath result;
  if (L == 1) {
    result.vertex = {0};
    return result;
  }
  const auto off = offsets_of(sizes);
  DeletionGraph g;
  const int nv = off[L];
  g.in.resize(nv);
  g.out.resize(nv);
  g.n_in.assign(nv, 0);
  g.n_out.assign(nv, 0);
  g.per_layer.assign(L - 1, 0);
  for (int i = 0; i + 1 < L; ++i)  // Graph.init: all edges between neighbouring layers
    for (int a = 0; a < sizes[i]; ++a)
      for (int b = 0; b < sizes[i + 1]; ++b) {
        const int e = static_cast<int>(g.from.size());
        g.from.push_back(off[i] + a);
        g.to.push_back(off[i + 1] + b);
        g.layer.push_back(i);
        g.value.push_back(weight(i, a, b));
        g.out[off[i] + a].push_back(e);
        g.in[off[i + 1] + b].push_back(e);
        ++g.n_out[off[i] + a];
        ++g.n_in[off[i + 1] + b];
        ++g.per_layer[i];
      }
  result.edges_evaluated = static_cast<long>(g.value.size());
  g.alive.assign(g.value.size(), 1);
  std::vector<int> order(g.value.size());
  std::iota(order.begin(), order.end(), 0);
  // Descending by value; ties by index so the result is deterministic.
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return g.value[x] > g.value[y]; });
  for (int e : order)
    if (g.alive[e] && g.per_layer[g.layer[e]] > 1) g.delete_edge(e);
  // One edge per layer is left; follow it from the start vertex.
  result.vertex.assign(L, 0);
  int v = 0;
  for (int i = 0; i + 1 < L; ++i) {
    int next = -1;
    for (int e : g.out[v])
      if (g.alive[e]) {
        next = g.to[e];
        result.value = std::max(result.value, g.value[e]);
      }
    if (next < 0) throw std::logic_error("graph algorithm: path broken");
    v = next;
    result.vertex[i + 1] = v - off[i + 1];
  }
  return result;
}

namespace {
LayeredPath backtrack(const std::vector<std::vector<double>>& best, const std::vector<std::vector<int>>& pred) {
  const int L = static_cast<int>(best.size());
  LayeredPath r;
  r.vertex.assign(L, 0);
  const auto& last = best[L - 1];
  int b = static_cast<int>(std::min_element(last.begin(), last.end()) - last.begin());
  r.value = last[b];
  for (int i = L - 1; i > 0; --i) {
    r.vertex[i] = b;
    b = pred[i][b];
  }
  return r;
}
}  // namespace

LayeredPath minmax_dp_path(const std::vector<int>& sizes, const EdgeWeight& weight) {
  check_sizes(sizes);
  const int L = static_cast<int>(sizes.size());
  std::vector<std::vector<double>> best(L);
  std::vector<std::vector<int>> pred(L);
  best[0] = {0.0};
  pred[0] = {0};
  long evaluated = 0;
  for (int i = 0; i + 1 < L; ++i) {
    best[i + 1].assign(sizes[i + 1], INFINITY);
    pred[i + 1].assign(sizes[i + 1], 0);
    for (int b = 0; b < sizes[i + 1]; ++b)
      for (int a = 0; a < sizes[i]; ++a) {
        const double v = std::max(best[i][a], weight(i, a, b));
        ++evaluated;
        if (v < best[i + 1][b]) {
          best[i + 1][b] = v;
          pred[i + 1][b] = a;
        }
      }
  }
  auto r = backtrack(best, pred);
  r.edges_evaluated = evaluated;
  return r;
}

LayeredPath minmax_path_lazy(const std::vector<int>& sizes, const EdgeWeight& weight, const EdgeWeight& lower_bound,
                             bool bound_is_weight) {
  check_sizes(sizes);
  const int L = static_cast<int>(sizes.size());
  LayeredPath r;
  r.vertex.assign(L, 0);
  if (L == 1) return r;
  // An entry offers vertex `to` of layer `layer + 1` via `from` at bottleneck `key`; `exact` once the
  // edge weight is known, else key uses the lower bound. Pop order: key, then exact entries, then
  // deeper layers (finish a path among equal keys), then smaller bounds.
  struct Entry {
    double key, bound;
    int layer, from, to;
    bool exact;
    bool operator<(const Entry& o) const {  // "lower priority than"
      if (key != o.key) return key > o.key;
      if (exact != o.exact) return !exact;
      if (layer != o.layer) return layer < o.layer;
      if (bound != o.bound) return bound > o.bound;
      return from != o.from ? from > o.from : to > o.to;
    }
  };
  std::vector<std::vector<char>> settled(L);
  std::vector<std::vector<int>> pred(L);
  for (int i = 0; i < L; ++i) {
    settled[i].assign(sizes[i], 0);
    pred[i].assign(sizes[i], 0);
  }
  std::priority_queue<Entry> queue;
  auto offer_successors = [&](int layer, int v, double dist) {
    for (int c = 0; c < sizes[layer + 1]; ++c)
      if (!settled[layer + 1][c]) {
        const double lb = lower_bound(layer, v, c);
        if (bound_is_weight) ++r.edges_evaluated;
        queue.push({std::max(dist, lb), lb, layer, v, c, bound_is_weight});
      }
  };
  settled[0][0] = 1;
  offer_successors(0, 0, 0.0);
  while (!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    if (settled[e.layer + 1][e.to]) continue;
    if (!e.exact) {
      const double w = weight(e.layer, e.from, e.to);
      ++r.edges_evaluated;
      queue.push({std::max(e.key, w), e.bound, e.layer, e.from, e.to, true});
      continue;
    }
    settled[e.layer + 1][e.to] = 1;
    pred[e.layer + 1][e.to] = e.from;
    if (e.layer + 2 == L) {  // first settled vertex of the last layer: optimal
      r.value = e.key;
      int v = e.to;
      for (int i = L - 1; i > 0; --i) {
        r.vertex[i] = v;
        v = pred[i][v];
      }
      return r;
    }
    offer_successors(e.layer + 1, e.to, e.key);
  }
  throw std::logic_error("lazy min-max path: no path (empty layer?)");
}

LayeredPath greedy_path(const std::vector<int>& sizes, const EdgeWeight& weight) {
  check_sizes(sizes);
  const int L = static_cast<int>(sizes.size());
  LayeredPath r;
  r.vertex.assign(L, 0);
  for (int i = 0; i + 1 < L; ++i) {
    double best = INFINITY;
    int arg = 0;
    for (int b = 0; b < sizes[i + 1]; ++b) {
      const double w = weight(i, r.vertex[i], b);
      ++r.edges_evaluated;
      if (w < best) {
        best = w;
        arg = b;
      }
    }
    r.vertex[i + 1] = arg;
    r.value = std::max(r.value, best);
  }
  return r;
}

}  // namespace cm::planning
