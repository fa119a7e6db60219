#include "mapping/stimulation_records.h"

#include <cmath>

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/validate.h"

namespace cm::mapping {

const std::vector<std::string>& pose_columns() {
  static const std::vector<std::string> cols = {"pos_x", "pos_y", "pos_z", "x_x", "x_y", "x_z",
                                                "y_x",   "y_y",   "y_z",   "z_x", "z_y", "z_z"};
  return cols;
}

namespace {

std::string row_name(const std::string& path, const std::vector<long>& lines, size_t i) {
  std::string s = "pulse " + std::to_string(i + 1);
  if (!lines.empty()) s += " (" + located(path, lines[i], "") + ")";
  return s;
}

void check(const StimulationRecords& r, const std::string& path, double tol) {
  check_muscle_names(r.muscles, path);
  const size_t n = r.poses.size();
  if (n < 3) throw InputError(located(path, 0, "need at least 3 pulses to map, found " + std::to_string(n)));
  if (r.muscles.empty())
    throw InputError(
        located(path, 0, "no response column: add one column per muscle (e.g. APB) next to the pose columns"));
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Matrix4d& T = r.poses[i];
    if (!T.allFinite()) throw InputError(row_name(path, r.lines, i) + ": pose has non-finite values");
    require_rigid(T, row_name(path, r.lines, i) + ": coil axes", tol);
    if (!(r.didt[i] > 0) || !std::isfinite(r.didt[i]))
      throw InputError(row_name(path, r.lines, i) + ": didt must be a positive number of A/s");
    for (size_t m = 0; m < r.muscles.size(); ++m)
      if (!std::isfinite(r.responses(i, m)))
        throw InputError(row_name(path, r.lines, i) + ": response '" + r.muscles[m] +
                         "' is not a number; fix or remove that pulse (pulses are never dropped silently)");
  }
}

}  // namespace

void check_muscle_names(const std::vector<std::string>& muscles, const std::string& where) {
  for (size_t m = 0; m < muscles.size(); ++m) {
    const std::string& name = muscles[m];
    if (name.empty()) throw InputError(located(where, 0, "empty response column name"));
    bool reserved = name == "didt";
    for (const auto& p : pose_columns()) reserved |= (p == name);
    if (reserved)
      throw InputError(located(
          where, 0,
          "response column name '" + name + "' is reserved for the pose and didt columns; name the muscle (e.g. APB)"));
    for (size_t k = 0; k < m; ++k)
      if (muscles[k] == name) throw InputError(located(where, 0, "response column name '" + name + "' is given twice"));
  }
}

StimulationRecords read_stimulation_records(const std::string& path, double tolerance) {
  CsvTable t = read_csv(path, /*allow_non_finite=*/true);
  std::vector<int> pose_idx;
  for (const auto& c : pose_columns()) pose_idx.push_back(t.require(c));
  const int didt_idx = t.find("didt");
  StimulationRecords r;
  std::vector<int> muscle_idx;
  for (size_t j = 0; j < t.columns.size(); ++j) {
    const std::string& c = t.columns[j];
    bool is_pose = false;
    for (const auto& p : pose_columns()) is_pose |= (p == c);
    if (is_pose || c == "didt") continue;
    r.muscles.push_back(c);
    muscle_idx.push_back(static_cast<int>(j));
  }
  const size_t n = t.rows.size();
  r.lines = t.lines;
  r.responses.resize(n, r.muscles.size());
  for (size_t i = 0; i < n; ++i) {
    const auto& row = t.rows[i];
    for (int k : pose_idx)
      if (!std::isfinite(row[k]))
        throw InputError(located(path, t.lines[i], "column '" + t.columns[k] + "' is not a finite number"));
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int k = 0; k < 3; ++k) {
      T(k, 3) = row[pose_idx[k]];
      T(k, 0) = row[pose_idx[3 + k]];
      T(k, 1) = row[pose_idx[6 + k]];
      T(k, 2) = row[pose_idx[9 + k]];
    }
    r.poses.push_back(T);
    r.didt.push_back(didt_idx >= 0 ? row[didt_idx] : 1e6);
    for (size_t m = 0; m < muscle_idx.size(); ++m) r.responses(i, m) = row[muscle_idx[m]];
  }
  check(r, path, tolerance);
  return r;
}

StimulationRecords make_stimulation_records(const std::vector<Eigen::Matrix4d>& poses, const Eigen::MatrixXd& responses,
                                            std::vector<std::string> muscles, std::vector<double> didt,
                                            double tolerance) {
  StimulationRecords r;
  r.poses = poses;
  if (responses.rows() != static_cast<Eigen::Index>(poses.size()))
    throw InputError("responses have " + std::to_string(responses.rows()) + " rows for " +
                     std::to_string(poses.size()) + " poses");
  r.responses = responses;
  if (muscles.empty())
    for (Eigen::Index m = 0; m < responses.cols(); ++m)
      muscles.push_back(responses.cols() == 1 ? "response" : "muscle" + std::to_string(m + 1));
  if (static_cast<Eigen::Index>(muscles.size()) != responses.cols())
    throw InputError("got " + std::to_string(muscles.size()) + " muscle names for " + std::to_string(responses.cols()) +
                     " response columns");
  r.muscles = std::move(muscles);
  r.didt = didt.empty() ? std::vector<double>(poses.size(), 1e6) : std::move(didt);
  if (r.didt.size() != poses.size()) throw InputError("didt must have one value per pose");
  check(r, "", tolerance);
  return r;
}

void write_stimulation_records(const std::string& path, const StimulationRecords& r) {
  check(r, path, 1e-3);
  std::vector<std::string> cols = pose_columns();
  cols.push_back("didt");
  for (const auto& m : r.muscles) cols.push_back(m);
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < r.poses.size(); ++i) {
    const auto& T = r.poses[i];
    std::vector<double> row = {T(0, 3), T(1, 3), T(2, 3), T(0, 0), T(1, 0), T(2, 0),  T(0, 1),
                               T(1, 1), T(2, 1), T(0, 2), T(1, 2), T(2, 2), r.didt[i]};
    for (Eigen::Index m = 0; m < r.responses.cols(); ++m) row.push_back(r.responses(i, m));
    rows.push_back(row);
  }
  write_csv(path, cols, rows, 12);
}

}  // namespace cm::mapping
