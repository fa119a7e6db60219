#include "core/validate.h"

#include <cmath>
#include <cstdio>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/rigid_transform.h"

namespace cm {
namespace {

std::string g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string element(size_t rows, size_t cols, size_t i, long first_row) {
  if (rows == 1 && cols == 1) return "";
  if (rows == 1 && cols == 3) return std::string(" ") + "xyz"[i];
  std::string s = rows > 1 ? " row " + std::to_string(long(i / cols) + first_row) : "";
  if (cols > 1) s += (s.empty() ? " column " : ", column ") + std::to_string(i % cols);
  return s;
}

}  // namespace

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw InputError(what + " is " + g(value) + " (expected a finite number)");
}

void require_finite(const double* data, size_t rows, size_t cols, const std::string& what, long first_row) {
  for (size_t i = 0; i < rows * cols; ++i)
    if (!std::isfinite(data[i]))
      throw InputError(what + element(rows, cols, i, first_row) + " is " + g(data[i]) + " (expected finite numbers)");
}

void require_magnitude(double value, double limit, const std::string& what, const std::string& unit) {
  require_finite(value, what);
  if (std::abs(value) > limit)
    throw InputError(what + " is " + g(value) + (unit.empty() ? "" : " " + unit) + ", beyond the limit of +-" +
                     g(limit) + (unit.empty() ? "" : " " + unit));
}

void require_range(double value, double lo, double hi, const std::string& what) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw InputError(what + " is " + g(value) + " (expected a finite number in [" + g(lo) + ", " + g(hi) + "])");
}

void require_coordinates(const double* data, size_t rows, size_t cols, double limit, const std::string& what,
                         long first_row) {
  require_finite(data, rows, cols, what, first_row);
  for (size_t i = 0; i < rows * cols; ++i)
    if (std::abs(data[i]) > limit)
      throw InputError(what + element(rows, cols, i, first_row) + " is " + g(data[i]) + " mm, beyond the limit of +-" +
                       g(limit) + " mm (wrong units or a corrupt value?)");
}

void require_coordinate_columns(const CsvTable& t, const std::vector<int>& columns, const std::string& path) {
  for (size_t i = 0; i < t.rows.size(); ++i)
    for (int c : columns)
      require_magnitude(t.rows[i][size_t(c)], limits::kMaxCoordinateMm,
                        located(path, i < t.lines.size() ? t.lines[i] : 0, "column " + t.columns[size_t(c)]), "mm");
}

void require_rigid(const Eigen::Matrix4d& T, const std::string& what, double tolerance) {
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> rm = T;
  require_finite(rm.data(), 4, 4, what);
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw InputError(what + ": the last row must be 0 0 0 1 (a 4x4 rigid transform)");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double err = orthonormality_error(R);
  if (err > tolerance || !(R.determinant() > 0))
    throw InputError(what + ": the rotation part is not a rotation (|R^T R - I| = " + g(err) +
                     ", det = " + g(R.determinant()) + "; expected orthonormal within " + g(tolerance) +
                     " and right-handed, det +1)");
  for (int k = 0; k < 3; ++k)
    if (std::abs(T(k, 3)) > limits::kMaxCoordinateMm)
      throw InputError(what + ": translation " + std::string(1, char('x' + k)) + " is " + g(T(k, 3)) +
                       " mm, beyond the limit of +-" + g(limits::kMaxCoordinateMm) + " mm (wrong units?)");
}

size_t require_count(double count, size_t limit, const std::string& what, size_t min,
                     const std::string& override_hint) {
  if (std::isnan(count) || count < double(min))
    throw InputError(what + " is " + g(count) + " (expected at least " + std::to_string(min) + ")");
  if (count > double(limit))
    throw InputError(what + " is " + g(count) + ", above the limit of " + std::to_string(limit) +
                     (override_hint.empty() ? "" : " (" + override_hint + ")"));
  return static_cast<size_t>(count);
}

}  // namespace cm
