#include "coil/measured_grid.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "coil/coil_nifti.h"
#include "coil/load_coil.h"
#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::coil {
namespace {

// The sorted distinct values of v (within tol of each other counted once).
std::vector<double> distinct(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

Coil read_measured_csv(const std::string& path, double didt) {
  const CsvTable t = read_csv(path);
  const int cx = t.require("x"), cy = t.require("y"), cz = t.require("z");
  const int ex = t.require("Ex"), ey = t.require("Ey"), ez = t.require("Ez");
  require_coordinate_columns(t, {cx, cy, cz}, path);
  const size_t n = t.rows.size();
  if (n < 8)
    throw_input_error(path, 0, "a measured grid needs at least 2 x 2 x 2 nodes, got " + std::to_string(n) + " rows");
  require_count(double(n), limits::kMaxVoxels, path + ": grid nodes");
  // The spacing: the median gap between distinct coordinates along the three axes (a node off the
  // lattice then shows as such, named by its line, instead of changing the spacing).
  std::vector<double> axes[3], gaps;
  for (const auto& r : t.rows)
    for (int k = 0; k < 3; ++k) axes[k].push_back(r[k == 0 ? cx : k == 1 ? cy : cz]);
  std::vector<double> lo(3);
  for (int k = 0; k < 3; ++k) {
    const auto d = distinct(axes[k], 1e-9 * (1 + std::abs(axes[k][0])));
    if (d.size() < 2)
      throw_input_error(path, 0, std::string("the grid needs at least 2 distinct ") + "xyz"[k] + " values");
    for (size_t i = 1; i < d.size(); ++i) gaps.push_back(d[i] - d[i - 1]);
    lo[k] = d.front();
  }
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double h = gaps[gaps.size() / 2];
  const double tol = 0.01 * h;
  int dims[3];
  for (int k = 0; k < 3; ++k) {
    const double span = *std::max_element(axes[k].begin(), axes[k].end()) - lo[k];
    dims[k] = int(std::lround(span / h)) + 1;
  }
  const size_t nodes = size_t(dims[0]) * dims[1] * dims[2];
  require_count(double(nodes), limits::kMaxVoxels, path + ": grid nodes");
  for (size_t r = 0; r < n; ++r)
    for (int k = 0; k < 3; ++k) {
      const double f = (t.rows[r][k == 0 ? cx : k == 1 ? cy : cz] - lo[k]) / h;
      if (std::abs(f - std::round(f)) * h > tol)
        throw_input_error(path, t.lines[r],
                          std::string("column ") + "xyz"[k] + " is off the grid of spacing " + std::to_string(h) +
                              " mm (by more than 1 % of it)");
    }
  if (nodes != n)
    throw_input_error(path, 0,
                      "the rows do not fill a regular grid of spacing " + std::to_string(h) +
                          " mm: " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                          std::to_string(dims[2]) + " = " + std::to_string(nodes) + " nodes, " + std::to_string(n) +
                          " rows (spacings must be equal along x, y and z)");
  auto p = std::make_shared<SampledPotential>();
  p->origin = Eigen::Vector3d(lo[0], lo[1], lo[2]);
  p->spacing = h;
  p->nx = dims[0];
  p->ny = dims[1];
  p->nz = dims[2];
  p->values.assign(4 * nodes, 0.0f);
  std::vector<char> seen(nodes, 0);
  for (size_t r = 0; r < n; ++r) {
    const auto& row = t.rows[r];
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      const double f = (row[k == 0 ? cx : k == 1 ? cy : cz] - lo[k]) / h;
      idx[k] = int(std::lround(f));
      if (std::abs(f - idx[k]) * h > tol)
        throw_input_error(path, t.lines[r],
                          std::string("column ") + "xyz"[k] + " is off the grid of spacing " + std::to_string(h) +
                              " mm (by more than 1 % of it)");
    }
    const size_t node = idx[0] + size_t(dims[0]) * (idx[1] + size_t(dims[1]) * idx[2]);
    if (seen[node]) throw_input_error(path, t.lines[r], "this grid node appears twice");
    seen[node] = 1;
    const double e[3] = {row[ex], row[ey], row[ez]};
    for (int c = 0; c < 3; ++c) p->values[4 * node + c] = float(-e[c] / didt);
  }
  Coil coil;
  coil.potential = p;
  coil.name = path;
  coil.notes.push_back("measured E grid (" + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                       std::to_string(dims[2]) + " nodes, " + std::to_string(h) + " mm) at dI/dt " +
                       std::to_string(didt) + " A/s, stored as A = -E / (dI/dt)");
  return coil;
}

}  // namespace

Coil read_measured_grid(const std::string& path, double didt) {
  if (!std::isfinite(didt) || didt <= 0 || didt > limits::kMaxDidt)
    throw InputError("measured dI/dt is " + std::to_string(didt) + " (expected a finite value in (0, " +
                     std::to_string(limits::kMaxDidt) + "] A/s)");
  Coil coil;
  if (is_nifti_path(path)) {
    coil = read_coil_nifti(path);  // E in V/m in place of A
    auto p = std::make_shared<SampledPotential>(*coil.potential);
    for (size_t i = 0; i < p->values.size(); ++i) p->values[i] = float(-double(p->values[i]) / didt);
    coil.potential = p;
    coil.source = "measured E grid " + path;
    coil.notes = {"measured E grid at dI/dt " + std::to_string(didt) + " A/s, stored as A = -E / (dI/dt)"};
  } else {
    coil = read_measured_csv(path, didt);
    coil.source = "measured E grid " + path;
  }
  validate_coil(coil, path);
  return coil;
}

}  // namespace cm::coil
