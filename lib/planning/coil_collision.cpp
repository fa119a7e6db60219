#include "planning/coil_collision.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::planning {

namespace {
double tick_count(double lo, double hi, double spacing) {
  return std::max(1.0, std::ceil((hi - lo) / spacing - 1e-9)) + 1;
}

std::vector<double> ticks(double lo, double hi, double spacing) {
  const int n = static_cast<int>(tick_count(lo, hi, spacing)) - 1;
  std::vector<double> t;
  for (int i = 0; i <= n; ++i) t.push_back(lo + (hi - lo) * i / n);
  return t;
}

void box_surface(double x0, double x1, double y0, double y1, double z0, double z1, double spacing, int part,
                 std::vector<Eigen::Vector3d>& pts, std::vector<int>& parts) {
  // Samples on the box surface, counted before any is made (a spacing of 0.001 mm would ask for
  // ~1e11 of them).
  const double nx = tick_count(x0, x1, spacing), ny = tick_count(y0, y1, spacing), nz = tick_count(z0, z1, spacing);
  const double surface = nx * ny * nz - std::max(0.0, nx - 2) * std::max(0.0, ny - 2) * std::max(0.0, nz - 2);
  require_count(double(pts.size()) + surface, limits::kMaxCasingPoints,
                "coil casing: samples on the casing surface at a spacing of " + std::to_string(spacing) + " mm", 1,
                "use a larger casing spacing");
  const auto X = ticks(x0, x1, spacing), Y = ticks(y0, y1, spacing), Z = ticks(z0, z1, spacing);
  // Lattice points on the box surface in (i, j, k) lexicographic order; interior (i, j) columns
  // contribute only their bottom and top k, so the work is proportional to the surface.
  for (size_t i = 0; i < X.size(); ++i)
    for (size_t j = 0; j < Y.size(); ++j) {
      const bool side = i == 0 || j == 0 || i + 1 == X.size() || j + 1 == Y.size();
      for (size_t k = 0; k < Z.size(); k = (side || k + 1 == Z.size()) ? k + 1 : Z.size() - 1) {
        pts.emplace_back(X[i], Y[j], Z[k]);
        parts.push_back(part);
      }
    }
}
}  // namespace

const char* casing_part_name(int part) { return part == 1 ? "handle" : "casing"; }

CasingSamples casing_part_samples(const CoilCasing& c) {
  const bool finite = std::isfinite(c.x_min) && std::isfinite(c.x_max) && std::isfinite(c.y_min) &&
                      std::isfinite(c.y_max) && std::isfinite(c.z_min) && std::isfinite(c.z_max) &&
                      std::isfinite(c.handle_length_mm) && std::isfinite(c.handle_x_min) &&
                      std::isfinite(c.handle_x_max) && std::isfinite(c.handle_z_min) && std::isfinite(c.handle_z_max);
  if (!finite || !(c.x_max > c.x_min) || !(c.y_max > c.y_min) || !(c.z_max >= c.z_min) || !(c.sample_spacing_mm > 0) ||
      !(c.contact_tolerance_mm >= 0))
    throw InputError(
        "coil casing: expected finite x_min < x_max, y_min < y_max, z_min <= z_max, spacing > 0, "
        "tolerance >= 0");
  if (c.handle_length_mm < 0 ||
      (c.handle_length_mm > 0 && (!(c.handle_x_max > c.handle_x_min) || !(c.handle_z_max >= c.handle_z_min))))
    throw InputError("coil handle: expected length >= 0, handle_x_min < handle_x_max, handle_z_min <= handle_z_max");
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> parts;
  box_surface(c.x_min, c.x_max, c.y_min, c.y_max, c.z_min, c.z_max, c.sample_spacing_mm, 0, pts, parts);
  if (c.handle_length_mm > 0)
    box_surface(c.handle_x_min, c.handle_x_max, c.y_max, c.y_max + c.handle_length_mm, c.handle_z_min, c.handle_z_max,
                c.sample_spacing_mm, 1, pts, parts);
  CasingSamples out;
  out.points.resize(static_cast<long>(pts.size()), 3);
  for (size_t r = 0; r < pts.size(); ++r) out.points.row(static_cast<long>(r)) = pts[r].transpose();
  out.part = parts;
  return out;
}

PointMatrix casing_samples(const CoilCasing& casing) { return casing_part_samples(casing).points; }

PoseClearance casing_clearance(const headsurface::HeadSurface& head, const Pose& coil_pose, const CoilCasing& casing) {
  if (!coil_pose.allFinite()) throw InputError("coil casing check: the coil pose is not finite");
  const CasingSamples S = casing_part_samples(casing);
  PoseClearance out;
  out.clearance_mm = 1e300;
  for (long r = 0; r < S.points.rows(); ++r) {
    const Eigen::Vector3d p =
        (coil_pose * Eigen::Vector4d(S.points(r, 0), S.points(r, 1), S.points(r, 2), 1)).head<3>();
    const double sd = head.signed_distance(p);
    if (sd < out.clearance_mm) out.clearance_mm = sd, out.closest_sample = p, out.part = casing_part_name(S.part[r]);
  }
  out.penetration_mm = std::max(0.0, -out.clearance_mm);
  out.collides = out.penetration_mm > casing.contact_tolerance_mm;
  return out;
}

PathCollision check_path_collision(const headsurface::HeadSurface& head, const std::vector<Pose>& poses,
                                   const CoilCasing& casing) {
  PathCollision out;
  for (size_t i = 0; i < poses.size(); ++i) {
    const PoseClearance c = casing_clearance(head, poses[i], casing);
    out.clearance_mm.push_back(c.clearance_mm);
    if (c.collides && out.first_colliding_pose < 0) {
      out.first_colliding_pose = static_cast<int>(i);
      out.penetration_mm = c.penetration_mm;
      out.part = c.part;
    }
  }
  return out;
}

}  // namespace cm::planning
