// CGAL Poisson reconstruction (its own file: the heaviest CGAL compile; needs Eigen). The output
// mesher's triangle size and approximation bounds are set to about one point spacing (CGAL's
// defaults, 30 spacings, give a few hundred triangles for a head).
#define CGAL_EIGEN3_ENABLED 1
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>

#include <utility>
#include <vector>

#include "headmodel/head_from_points.h"

namespace cm::headmodel {

TriangleMesh reconstruct_poisson(const PointsRef& points, int neighbours) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  using Vector = Kernel::Vector_3;
  using Pwn = std::pair<Point, Vector>;
  std::vector<Pwn> p;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    p.emplace_back(Point(points(i, 0), points(i, 1), points(i, 2)), Vector(0, 0, 0));
  const auto params = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>())
                          .normal_map(CGAL::Second_of_pair_property_map<Pwn>());
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(p, neighbours, params);
  const Eigen::RowVector3d c = points.colwise().mean();
  for (auto& [q, n] : p)  // heads are star-shaped about their centroid: normals point away from it
    if ((q.x() - c.x()) * n.x() + (q.y() - c.y()) * n.y() + (q.z() - c.z()) * n.z() < 0) n = -n;
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
      p, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>()));
  CGAL::Surface_mesh<Point> out;
  CGAL::poisson_surface_reconstruction_delaunay(p.begin(), p.end(), CGAL::First_of_pair_property_map<Pwn>(),
                                                CGAL::Second_of_pair_property_map<Pwn>(), out, spacing,
                                                /*sm_angle=*/20.0, /*sm_radius=*/1.0, /*sm_distance=*/0.1);
  TriangleMesh m;
  m.vertices.resize(Eigen::Index(out.number_of_vertices()), 3);
  std::vector<int> index(out.num_vertices(), -1);
  int k = 0;
  for (auto v : out.vertices()) {
    const Point& q = out.point(v);
    m.vertices.row(k) << q.x(), q.y(), q.z();
    index[size_t(v)] = k++;
  }
  std::vector<std::array<int, 3>> faces;
  for (auto f : out.faces()) {
    std::array<int, 3> t{};
    int j = 0;
    for (auto v : CGAL::vertices_around_face(out.halfedge(f), out))
      if (j < 3) t[size_t(j++)] = index[size_t(v)];
    if (j == 3) faces.push_back(t);
  }
  m.faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) m.faces.row(Eigen::Index(i)) << faces[i][0], faces[i][1], faces[i][2];
  return m;
}

}  // namespace cm::headmodel
