#include "io/per_vertex_normals.h"

#include <Eigen/Geometry>

namespace cm::io {

PointMatrix per_vertex_normals(const PointMatrix& vertices, const MeshFaces& faces) {
  PointMatrix normals = PointMatrix::Zero(vertices.rows(), 3);
  for (long f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)), c = vertices.row(faces(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) normals.row(faces(f, k)) += n;
  }
  for (long i = 0; i < normals.rows(); ++i) {
    const double len = normals.row(i).norm();
    if (len > 0) normals.row(i) /= len;
  }
  return normals;
}

double enclosed_volume(const PointMatrix& vertices, const MeshFaces& faces) {
  double six_v = 0;
  for (long f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)), c = vertices.row(faces(f, 2));
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace cm::io
