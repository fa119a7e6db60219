#include "calibration/calibration_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::calibration {

std::vector<std::string> pose_columns(const std::string& prefix) {
  std::vector<std::string> names;
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 4; ++c) names.push_back(prefix + std::to_string(r) + std::to_string(c));
  return names;
}

namespace {

std::vector<int> require_columns(const CsvTable& t, const std::string& prefix) {
  std::vector<int> idx;
  for (const auto& name : pose_columns(prefix)) idx.push_back(t.require(name));
  return idx;
}

// Translations (columns *14, *24, *34) within limits::kMaxCoordinateMm: a 1e300 mm entry is a
// corrupt row, reported as such instead of as a failed fit.
Pose pose_from_row(const std::vector<double>& row, const std::vector<int>& idx, const CsvTable& t,
                   const std::string& path, long line) {
  Pose T = Pose::Identity();
  for (int k = 0; k < 12; ++k) T(k / 4, k % 4) = row[idx[k]];
  for (int k : {3, 7, 11})
    require_magnitude(row[idx[k]], limits::kMaxCoordinateMm,
                      located(path, line, "column " + t.columns[idx[k]] + " (a translation)"), "mm");
  return T;
}

}  // namespace

CalibrationData read_calibration_csv(const std::string& path) {
  CsvTable t = read_csv(path);
  CalibrationData d;
  d.path = path;
  const auto ia = require_columns(t, "A");
  const auto ib = require_columns(t, "B");
  const bool probe = t.find("C11") >= 0;
  std::vector<int> ic;
  if (probe) ic = require_columns(t, "C");
  for (size_t i = 0; i < t.rows.size(); ++i) {
    d.A.push_back(pose_from_row(t.rows[i], ia, t, path, t.lines[i]));
    d.B.push_back(pose_from_row(t.rows[i], ib, t, path, t.lines[i]));
    if (probe) d.C.push_back(pose_from_row(t.rows[i], ic, t, path, t.lines[i]));
    d.lines.push_back(t.lines[i]);
  }
  if (d.A.empty()) throw_input_error(path, 0, "no data rows (expected one robot pose per row)");
  return d;
}

void write_calibration_csv(const std::string& path, const CalibrationData& data) {
  std::vector<std::string> cols = pose_columns("A");
  for (const auto& c : pose_columns("B")) cols.push_back(c);
  if (data.has_probe())
    for (const auto& c : pose_columns("C")) cols.push_back(c);
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < data.size(); ++i) {
    std::vector<double> row;
    auto add = [&row](const Pose& T) {
      for (int k = 0; k < 12; ++k) row.push_back(T(k / 4, k % 4));
    };
    add(data.A[i]);
    add(data.B[i]);
    if (data.has_probe()) add(data.C[i]);
    rows.push_back(row);
  }
  write_csv(path, cols, rows, 12);
}

std::vector<std::string> rigidity_warnings(const CalibrationData& data, double tolerance) {
  std::vector<std::string> out;
  auto check = [&](const std::vector<Pose>& poses, const char* name) {
    std::ostringstream rows;
    size_t count = 0;
    double worst = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Matrix3d R = poses[i].topLeftCorner<3, 3>();
      const double err = orthonormality_error(R);
      if (err > tolerance || R.determinant() < 0) {
        if (count < 20) {
          rows << (count ? ", " : "") << (i + 1);
          if (i < data.lines.size() && data.lines[i] > 0) rows << " (line " << data.lines[i] << ")";
        }
        ++count;
        worst = std::max(worst, err);
      }
    }
    if (count == 0) return;
    std::ostringstream msg;
    msg << located(data.path, 0, "") << count << " " << name << " matri" << (count == 1 ? "x" : "ces")
        << " not rigid (rotation part not orthonormal within " << tolerance << ", worst |R^T R - I| = " << worst
        << ") in data row" << (count == 1 ? " " : "s ") << rows.str() << (count > 20 ? ", ..." : "");
    out.push_back(msg.str());
  };
  check(data.A, "A (robot)");
  check(data.B, "B (marker)");
  check(data.C, "C (probe)");
  return out;
}

RowRange parse_row_range(const std::string& text, size_t size, const std::string& option) {
  RowRange r;
  auto bad = [&](const std::string& why) -> RowRange {
    throw InputError(option + " '" + text + "': " + why +
                     " (expected FIRST:LAST, 1-based, inclusive, within 1:" + std::to_string(size) + ")");
  };
  long a = 0, b = 0;
  char colon = 0, extra = 0;
  int got = std::sscanf(text.c_str(), "%ld %c %ld %c", &a, &colon, &b, &extra);
  if (got == 1) {
    b = a;
  } else if (got != 3 || colon != ':') {
    return bad("malformed");
  }
  if (a < 1 || b < a) return bad("empty or reversed range");
  if (static_cast<size_t>(b) > size) return bad("the data has only " + std::to_string(size) + " rows");
  r.first = static_cast<size_t>(a);
  r.last = static_cast<size_t>(b);
  return r;
}

CalibrationData select_rows(const CalibrationData& data, RowRange range) {
  CalibrationData out;
  out.path = data.path;
  for (size_t i = range.first - 1; i < range.last && i < data.size(); ++i) {
    out.A.push_back(data.A[i]);
    out.B.push_back(data.B[i]);
    if (data.has_probe()) out.C.push_back(data.C[i]);
    out.lines.push_back(i < data.lines.size() ? data.lines[i] : 0);
  }
  return out;
}

}  // namespace cm::calibration
