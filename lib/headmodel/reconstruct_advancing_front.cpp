// CGAL advancing-front and scale-space reconstructions (kept apart from the rest: CGAL compiles slowly).
#define CGAL_EIGEN3_ENABLED 1
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Scale_space_reconstruction_3/Advancing_front_mesher.h>
#include <CGAL/Scale_space_reconstruction_3/Jet_smoother.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>
#include <CGAL/compute_average_spacing.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "headmodel/head_from_points.h"

namespace cm::headmodel {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

std::vector<Point> cgal_points(const PointsRef& p) {
  std::vector<Point> out;
  out.reserve(size_t(p.rows()));
  for (Eigen::Index i = 0; i < p.rows(); ++i) out.emplace_back(p(i, 0), p(i, 1), p(i, 2));
  return out;
}

// Facets with an edge longer than `bound` are never added: without this the advancing front
// bridges the gaps between digitised areas (face and scalp) with long triangles far from the skin.
struct MaxEdgePriority {
  double bound;
  template <typename AdvancingFront, typename Cell_handle>
  double operator()(const AdvancingFront& adv, Cell_handle& c, const int& index) const {
    for (int i = 1; i <= 3; ++i)
      if (CGAL::squared_distance(c->vertex((index + i) % 4)->point(), c->vertex((index + i % 3 + 1) % 4)->point()) >
          bound * bound)
        return adv.infinity();
    return adv.smallest_radius_delaunay_sphere(c, index) * (1 + 1e-9 * tie_break(c, index));
  }
  // The facets of a sliver tetrahedron share its circumsphere as their smallest empty sphere, so
  // their priorities tie exactly, and CGAL orders ties by memory address (its border set holds
  // (priority, pointer) pairs): two calls in one process could pick different diagonals. A number in
  // [0, 1) from the facet's vertex coordinates, independent of their order, makes such ties
  // deterministic without reordering any priorities more than 1e-9 apart (relative).
  template <typename Cell_handle>
  static double tie_break(Cell_handle& c, int index) {
    std::uint64_t h = 0;
    for (int i = 1; i <= 3; ++i) {
      const auto& p = c->vertex((index + i) % 4)->point();
      std::uint64_t v = 1469598103934665603ull;  // FNV-1a over the coordinates' bits
      for (const double x : {p.x(), p.y(), p.z()}) {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        v = (v ^ bits) * 1099511628211ull;
      }
      h += v;  // a sum: the same for any vertex order
    }
    return double(h >> 11) * 0x1p-53;
  }
};

double edge_bound(const std::vector<Point>& p, double max_edge) {
  if (max_edge > 0) return max_edge;
  return 3.0 * CGAL::compute_average_spacing<CGAL::Sequential_tag>(p, 6);
}

template <class Facets>
TriangleMesh mesh_from(const PointsRef& points, const Facets& facets) {
  TriangleMesh m;
  m.vertices = points;
  m.faces.resize(Eigen::Index(facets.size()), 3);
  Eigen::Index f = 0;
  for (const auto& t : facets) {
    m.faces.row(f++) << int(t[0]), int(t[1]), int(t[2]);
  }
  return m;
}
}  // namespace

TriangleMesh reconstruct_advancing_front(const PointsRef& points, double max_edge) {
  const std::vector<Point> p = cgal_points(points);
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(p.begin(), p.end(), std::back_inserter(facets),
                                               MaxEdgePriority{edge_bound(p, max_edge)});
  return mesh_from(points, facets);
}

TriangleMesh reconstruct_scale_space(const PointsRef& points, int neighbours, double max_edge) {
  const std::vector<Point> p = cgal_points(points);
  const double bound = edge_bound(p, max_edge);
  CGAL::Scale_space_surface_reconstruction_3<Kernel> r(p.begin(), p.end());
  r.increase_scale(2, CGAL::Scale_space_reconstruction_3::Jet_smoother<Kernel>(neighbours));
  r.reconstruct_surface(CGAL::Scale_space_reconstruction_3::Advancing_front_mesher<Kernel>(bound));
  // The mesher triangulates the smoothed points; the facets index the input order, so the mesh is
  // laid over the original (unsmoothed) positions, as Digne et al. do ("back-projection").
  std::vector<std::array<std::size_t, 3>> facets(r.facets_begin(), r.facets_end());
  return mesh_from(points, facets);
}

}  // namespace cm::headmodel
