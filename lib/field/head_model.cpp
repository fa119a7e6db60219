#include "field/head_model.h"

#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::field {

HeadModelKind parse_head_model(const std::string& s) {
  if (s == "air") return HeadModelKind::Air;
  if (s == "sphere") return HeadModelKind::Sphere;
  throw InputError("unknown head model '" + s + "' (expected air or sphere)");
}

const char* head_model_name(HeadModelKind k) { return k == HeadModelKind::Air ? "air" : "sphere"; }

void validate_head_model(const HeadModel& m) {
  if (m.kind == HeadModelKind::Air) return;
  require_coordinates(m.centre.transpose(), limits::kMaxCoordinateMm, "sphere centre");
  if (!std::isfinite(m.radius) || m.radius <= 0)
    throw InputError("sphere radius is " + std::to_string(m.radius) + " (expected a finite radius > 0 mm)");
  require_magnitude(m.radius, limits::kMaxCoordinateMm, "sphere radius", "mm");
}

namespace {

double segment_distance(const Eigen::Vector3d& c, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((c - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm();
}

double ring_distance(const Eigen::Vector3d& c, const coil::Ring& r) {
  const Eigen::Vector3d n = r.normal.normalized();
  const Eigen::Vector3d d = c - r.centre;
  const double h = d.dot(n);
  const double rho = (d - h * n).norm();
  return std::hypot(h, rho - r.radius);
}

std::string mm(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v << " mm";
  return s.str();
}

}  // namespace

void check_sphere_geometry(const HeadModel& m, const coil::Coil& coil, const PointsRef& points,
                           const std::vector<Eigen::Matrix4d>& poses) {
  if (m.kind == HeadModelKind::Air) return;
  validate_head_model(m);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double d = (points.row(i).transpose() - m.centre).norm();
    if (d > m.radius)
      throw InputError("point " + std::to_string(i) + " lies " + mm(d) + " from the sphere centre, outside the sphere of radius " +
                       mm(m.radius) + " (the sphere model holds inside the conductor only)");
  }
  const std::vector<double> centres = sphere_centres_in_coil(m, poses);
  for (size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d c(centres[3 * k], centres[3 * k + 1], centres[3 * k + 2]);
    auto fail = [&](const std::string& element, size_t index, double d) {
      throw InputError("coil " + element + " " + std::to_string(index) + " comes within " + mm(d) +
                       " of the sphere centre at pose " + std::to_string(k) + ", inside the sphere of radius " +
                       mm(m.radius) + " (the sphere model needs the coil outside the conductor)");
    };
    for (size_t i = 0; i < coil.segments.size(); ++i) {
      const double d = segment_distance(c, coil.segments[i].a, coil.segments[i].b);
      if (d < m.radius) fail("segment", i, d);
    }
    for (size_t i = 0; i < coil.rings.size(); ++i) {
      const double d = ring_distance(c, coil.rings[i]);
      if (d < m.radius) fail("ring", i, d);
    }
    for (size_t i = 0; i < coil.dipoles.size(); ++i) {
      const double d = (coil.dipoles[i].position - c).norm();
      if (d < m.radius) fail("dipole", i, d);
    }
  }
}

std::vector<double> sphere_centres_in_coil(const HeadModel& m, const std::vector<Eigen::Matrix4d>& poses) {
  std::vector<double> out;
  out.reserve(3 * poses.size());
  for (const auto& T : poses) {
    const Eigen::Vector3d c = T.topLeftCorner<3, 3>().transpose() * (m.centre - T.topRightCorner<3, 1>());
    out.insert(out.end(), {c.x(), c.y(), c.z()});
  }
  return out;
}

}  // namespace cm::field
