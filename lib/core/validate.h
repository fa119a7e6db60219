#pragma once
// Shared input validators: the one implementation of each check that the CLI readers, the library
// workflows and the Python bindings all call, so every boundary rejects the same input with the
// same message. Each throws cm::InputError naming `what` (a file, "file:line", an argument such as
// "points" or "--didt") and the offending row/column and value; none of them modifies its input.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace cm {

// Rigid-pose tolerance: max |R^T R - I| element, the default of pose files and stimulation records
// (poses written with 4 decimals pass; float32 poses are within 1e-6).
constexpr double kRigidTolerance = 1e-3;

// value must be finite: "what is nan (expected a finite number)".
void require_finite(double value, const std::string& what);

// Every element of a row-major rows x cols block must be finite; names the first offending row
// (0-based, as numpy indexes it, unless first_row says where row 0 starts, e.g. 1 for "pulse 1")
// and column. A single row of 3 (a vector) is named by component: "centre z is nan".
void require_finite(const double* data, size_t rows, size_t cols, const std::string& what, long first_row = 0);

template <class Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const std::string& what, long first_row = 0) {
  // Eigen blocks need not be contiguous: check element by element through a row-major copy only
  // when something is wrong.
  if (m.derived().allFinite()) return;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> copy = m.derived().template cast<double>();
  require_finite(copy.data(), size_t(copy.rows()), size_t(copy.cols()), what, first_row);
}

// |value| <= limit (and finite): "what is 1e+300, beyond the limit of 1e+06 <unit>".
void require_magnitude(double value, double limit, const std::string& what, const std::string& unit = "");

// lo <= value <= hi and finite (NaN fails): "what is nan (expected a finite number in [0, 1e+06])".
void require_range(double value, double lo, double hi, const std::string& what);

// Every element of a rows x cols block finite and within +-limit (coordinates, limits.h).
void require_coordinates(const double* data, size_t rows, size_t cols, double limit, const std::string& what,
                         long first_row = 0);

template <class Derived>
void require_coordinates(const Eigen::DenseBase<Derived>& m, double limit, const std::string& what,
                         long first_row = 0) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> copy = m.derived().template cast<double>();
  require_coordinates(copy.data(), size_t(copy.rows()), size_t(copy.cols()), limit, what, first_row);
}

struct CsvTable;
// The given columns of every row of a CSV table hold coordinates within +-limits::kMaxCoordinateMm:
// "path:line: column x is 1e+300 mm, beyond the limit ..." (a corrupt row, named, instead of a fit
// that fails later with a misleading message).
void require_coordinate_columns(const CsvTable& table, const std::vector<int>& columns, const std::string& path);

// A rigid transform: finite, last row 0 0 0 1, |R^T R - I| <= tolerance, det R > 0, translation
// within limits::kMaxCoordinateMm.
void require_rigid(const Eigen::Matrix4d& T, const std::string& what, double tolerance = kRigidTolerance);

// A count (given as double, so 1e9 or an overflowing product is seen before any conversion) within
// [min, limit]: "what is 1e+09, above the limit of 2000000 (<override>)". Returns it as size_t.
size_t require_count(double count, size_t limit, const std::string& what, size_t min = 0,
                     const std::string& override_hint = "");

}  // namespace cm
