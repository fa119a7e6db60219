#include "field/head_model.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"
#include "field/sphere_fit.h"

namespace cm::field {

HeadModelKind parse_head_model(const std::string& s) {
  if (s == "air") return HeadModelKind::Air;
  if (s == "sphere") return HeadModelKind::Sphere;
  throw InputError("unknown head model '" + s + "' (expected air or sphere)");
}

const char* head_model_name(HeadModelKind k) { return k == HeadModelKind::Air ? "air" : "sphere"; }

void to_json(nlohmann::json& j, const HeadModel& m) {
  j = {{"kind", head_model_name(m.kind)}};
  if (m.kind == HeadModelKind::Air) return;
  if (m.scalp) {
    j["fit"] = "local";
    j["fit_radius_mm"] = m.fit_radius_mm;
    j["scalp_vertices"] = m.scalp->rows();
  } else {
    j["fit"] = "explicit";
    j["centre_mm"] = {m.sphere.centre.x(), m.sphere.centre.y(), m.sphere.centre.z()};
    j["radius_mm"] = m.sphere.radius;
  }
}

void validate_head_model(const HeadModel& m) {
  if (m.kind == HeadModelKind::Air) return;
  if (m.scalp) {
    if (m.scalp->rows() < 4)
      throw InputError("scalp: a sphere fit needs at least 4 vertices, got " + std::to_string(m.scalp->rows()));
    require_coordinates(*m.scalp, limits::kMaxCoordinateMm, "scalp vertices");
    if (!std::isfinite(m.fit_radius_mm) || m.fit_radius_mm <= 0)
      throw InputError("sphere fit radius is " + std::to_string(m.fit_radius_mm) +
                       " (expected a finite radius > 0 mm)");
    return;
  }
  require_coordinates(m.sphere.centre.transpose(), limits::kMaxCoordinateMm, "sphere centre");
  if (!std::isfinite(m.sphere.radius) || m.sphere.radius <= 0)
    throw InputError("sphere radius is " + std::to_string(m.sphere.radius) + " (expected a finite radius > 0 mm)");
  require_magnitude(m.sphere.radius, limits::kMaxCoordinateMm, "sphere radius", "mm");
}

std::vector<Sphere> pose_spheres(const HeadModel& m, const std::vector<Eigen::Matrix4d>& coil_to_world) {
  if (m.kind == HeadModelKind::Air) return {};
  validate_head_model(m);
  if (!m.scalp) return std::vector<Sphere>(coil_to_world.size(), m.sphere);
  std::vector<Sphere> out;
  out.reserve(coil_to_world.size());
  const PointMatrix& s = *m.scalp;
  for (size_t k = 0; k < coil_to_world.size(); ++k) {
    const Eigen::RowVector3d o = coil_to_world[k].topRightCorner<3, 1>().transpose();
    std::vector<Eigen::Index> near;
    for (Eigen::Index i = 0; i < s.rows(); ++i)
      if ((s.row(i) - o).norm() <= m.fit_radius_mm) near.push_back(i);
    if (near.size() < 4)
      throw InputError("pose " + std::to_string(k) + ": " + std::to_string(near.size()) + " scalp vertices within " +
                       std::to_string(m.fit_radius_mm) +
                       " mm of the coil origin, too few for a local sphere (is the coil on this scalp?)");
    PointMatrix p(near.size(), 3);
    for (size_t j = 0; j < near.size(); ++j) p.row(j) = s.row(near[j]);
    const SphereFit f = fit_sphere(p, "scalp vertices under the coil at pose " + std::to_string(k));
    out.push_back({f.centre, f.radius, f.rms_mm});
  }
  return out;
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

// The coil element closest to c (coil frame): distance, kind and index.
struct Closest {
  double distance = INFINITY;
  const char* kind = "";
  size_t index = 0;
};

Closest closest_element(const coil::Coil& coil, const Eigen::Vector3d& c) {
  Closest best;
  auto take = [&](double d, const char* kind, size_t i) {
    if (d < best.distance) best = {d, kind, i};
  };
  for (size_t i = 0; i < coil.segments.size(); ++i)
    take(segment_distance(c, coil.segments[i].a, coil.segments[i].b), "segment", i);
  for (size_t i = 0; i < coil.rings.size(); ++i) take(ring_distance(c, coil.rings[i]), "ring", i);
  for (size_t i = 0; i < coil.dipoles.size(); ++i) take((coil.dipoles[i].position - c).norm(), "dipole", i);
  return best;
}

}  // namespace

size_t check_sphere_geometry(const HeadModel& m, const std::vector<Sphere>& spheres, const coil::Coil& coil,
                             const PointsRef& points, const std::vector<Eigen::Matrix4d>& coil_to_world,
                             bool refuse_points) {
  if (m.kind == HeadModelKind::Air) return 0;
  const std::vector<double> centres = sphere_centres_in_coil(spheres, coil_to_world);
  std::vector<char> failed(refuse_points ? 0 : points.rows(), 0);
  for (size_t k = 0; k < coil_to_world.size(); ++k) {
    const Sphere& s = spheres[k];
    const Closest near = closest_element(coil, Eigen::Vector3d(centres[3 * k], centres[3 * k + 1], centres[3 * k + 2]));
    const std::string at = " at pose " + std::to_string(k);
    if (!m.scalp && near.distance < s.radius)
      throw InputError(std::string("coil ") + near.kind + " " + std::to_string(near.index) + " comes within " +
                       mm(near.distance) + " of the sphere centre" + at + ", inside the sphere of radius " +
                       mm(s.radius) + " (the sphere model needs the coil outside the conductor)");
    const double limit = m.scalp ? near.distance : s.radius;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const double d = (points.row(i).transpose() - s.centre).norm();
      const bool fails = m.scalp ? d >= limit : d > limit;
      if (!fails) continue;
      if (!refuse_points) {
        failed[i] = 1;
        continue;
      }
      if (!m.scalp)
        throw InputError("point " + std::to_string(i) + " lies " + mm(d) +
                         " from the sphere centre, outside the sphere of radius " + mm(s.radius) +
                         " (the sphere model holds inside the conductor only)");
      throw InputError("point " + std::to_string(i) + " lies " + mm(d) + " from the centre of the sphere fitted" + at +
                       ", not closer than the coil (" + near.kind + " " + std::to_string(near.index) + " at " +
                       mm(near.distance) + "): no sphere about that centre holds the point and not the coil");
    }
  }
  return static_cast<size_t>(std::count(failed.begin(), failed.end(), 1));
}

std::vector<double> sphere_centres_in_coil(const std::vector<Sphere>& spheres,
                                           const std::vector<Eigen::Matrix4d>& coil_to_world) {
  std::vector<double> out;
  out.reserve(3 * coil_to_world.size());
  for (size_t k = 0; k < coil_to_world.size(); ++k) {
    const Eigen::Matrix4d& T = coil_to_world[k];
    const Eigen::Vector3d c = T.topLeftCorner<3, 3>().transpose() * (spheres[k].centre - T.topRightCorner<3, 1>());
    out.insert(out.end(), {c.x(), c.y(), c.z()});
  }
  return out;
}

HeadModel make_head_model(HeadModelKind kind, const std::optional<Eigen::Vector3d>& centre,
                          const std::optional<double>& radius, const PointMatrix* scalp) {
  HeadModel m;
  m.kind = kind;
  if (kind == HeadModelKind::Air) {
    if (centre || radius || scalp)
      throw InputError("a sphere centre, radius or scalp was given with head model air (use head model sphere)");
    return m;
  }
  if (scalp && (centre || radius))
    throw InputError("head model sphere: give either a scalp (local fits) or a centre and a radius, not both");
  if (scalp) {
    m.scalp = std::make_shared<const PointMatrix>(*scalp);
  } else {
    if (!centre || !radius)
      throw InputError("head model sphere: give a sphere centre and radius, or a scalp surface to fit it to");
    m.sphere.centre = *centre;
    m.sphere.radius = *radius;
  }
  validate_head_model(m);
  return m;
}

}  // namespace cm::field
