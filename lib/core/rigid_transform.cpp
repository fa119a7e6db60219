#include "core/rigid_transform.h"

#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm {

double orthonormality_error(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

Pose rigid_inverse(const Pose& T) {
  Pose inv = Pose::Identity();
  inv.topLeftCorner<3, 3>() = T.topLeftCorner<3, 3>().transpose();
  inv.topRightCorner<3, 1>() = -inv.topLeftCorner<3, 3>() * T.topRightCorner<3, 1>();
  return inv;
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

Pose read_pose_file(const std::string& path, double tolerance) {
  std::ifstream f(path);
  if (!f) throw_input_error(path, 0, "cannot open pose file");
  Pose T;
  std::string line;
  long lineno = 0;
  int row = 0;
  while (row < 4 && std::getline(f, line)) {
    ++lineno;
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream in(line);
    std::string first;
    if (!(in >> first) || first[0] == '#') continue;
    in.clear();
    in.str(line);
    int col = 0;
    std::string tok;
    while (in >> tok) {
      if (col == 4) throw_input_error(path, lineno, "expected 4 numbers per row, found more");
      try {
        size_t used = 0;
        T(row, col) = std::stod(tok, &used);
        if (used != tok.size()) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        throw_input_error(path, lineno, "expected a number, found '" + tok + "'");
      }
      ++col;
    }
    if (col != 4) throw_input_error(path, lineno, "expected 4 numbers per row, found " + std::to_string(col));
    ++row;
  }
  if (row != 4) throw_input_error(path, lineno, "expected 4 rows of a 4x4 matrix, found " + std::to_string(row));
  require_rigid(T, path, tolerance);
  return T;
}

}  // namespace cm
