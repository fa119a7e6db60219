#include "headmodel/surface_cleanup.h"

#include <vtkQuadricDecimation.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "core/input_error.h"
#include "core/json_members.h"
#include "io/per_vertex_normals.h"
#include "io/vtk_polydata.h"

namespace cm::headmodel {

TriangleMesh smooth_surface(const TriangleMesh& mesh, int iterations, double pass_band) {
  if (iterations < 0)
    throw InputError("smoothing: the number of iterations must be >= 0, got " + std::to_string(iterations));
  if (iterations == 0) return mesh;
  auto f = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
  f->SetInputData(io::polydata_from_mesh(mesh));
  f->SetNumberOfIterations(iterations);
  f->SetPassBand(pass_band);
  f->NormalizeCoordinatesOn();  // keeps the filter's behaviour independent of the head's size
  f->BoundarySmoothingOff();
  f->FeatureEdgeSmoothingOff();
  f->NonManifoldSmoothingOn();
  f->Update();
  TriangleMesh out = io::mesh_from_polydata(f->GetOutput(), "smoothing");
  orient_outward(out);
  return out;
}

void require_decimation_fraction(double reduction) {
  if (!(reduction >= 0 && reduction < 1))
    throw InputError("headmodel: --decimate (decimate) must lie in [0, 1), got " + std::to_string(reduction));
}

TriangleMesh decimate_surface(const TriangleMesh& mesh, double reduction) {
  if (reduction <= 0) return mesh;
  auto f = vtkSmartPointer<vtkQuadricDecimation>::New();
  f->SetInputData(io::polydata_from_mesh(mesh));
  f->SetTargetReduction(reduction);
  f->Update();
  TriangleMesh out = io::mesh_from_polydata(f->GetOutput(), "decimation");
  orient_outward(out);
  return out;
}

void orient_outward(TriangleMesh& m) {
  const Eigen::RowVector3d centre = m.vertices.colwise().mean();
  double s = 0;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    const Eigen::RowVector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                             c = m.vertices.row(m.faces(f, 2));
    s += (b - a).cross(c - a).dot((a + b + c) / 3 - centre);
  }
  if (s < 0) m.faces.col(1).swap(m.faces.col(2));
  m.normals = io::per_vertex_normals(m.vertices, m.faces);
}

void sort_faces(TriangleMesh& m) {
  std::vector<std::array<int, 3>> faces(size_t(m.faces.rows()));
  for (size_t f = 0; f < faces.size(); ++f) {
    auto& t = faces[f];
    for (int k = 0; k < 3; ++k) t[size_t(k)] = m.faces(Eigen::Index(f), k);
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(faces.begin(), faces.end());
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) m.faces(Eigen::Index(f), k) = faces[f][size_t(k)];
  m.normals = io::per_vertex_normals(m.vertices, m.faces);
}

EdgeCounts count_edges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(m.faces(f, k), m.faces(f, (k + 1) % 3))];
  EdgeCounts e;
  for (const auto& [edge, n] : uses) {
    ++e.total;
    e.boundary += n == 1;
    e.non_manifold += n > 2;
  }
  return e;
}

void to_json(nlohmann::json& j, const EdgeCounts& e) { describe_json(j, e); }

}  // namespace cm::headmodel
