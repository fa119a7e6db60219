#include "mapping/simulate_mapping.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"
#include "field/coil_field.h"
#include "planning/coil_target.h"

namespace cm::mapping {
namespace {

struct SurfacePoint {
  Eigen::Vector3d position, normal;  // normal: outward, interpolated from the vertex normals
};

// Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5) with barycentrics.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, Eigen::Vector3d& bary) {
  Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return bary = {1, 0, 0}, a;
  Eigen::Vector3d bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bary = {0, 1, 0}, b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return bary = {1 - v, v, 0}, a + v * ab;
  }
  Eigen::Vector3d cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return bary = {0, 0, 1}, c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return bary = {1 - w, 0, w}, a + w * ac;
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return bary = {0, 1 - w, w}, b + w * (c - b);
  }
  double denom = 1.0 / (va + vb + vc);
  double v = vb * denom, w = vc * denom;
  return bary = {1 - v - w, v, w}, a + ab * v + ac * w;
}

// Brute force over the scalp's triangles: scalps have a few thousand, and a session a few hundred
// sites, so this is milliseconds.
SurfacePoint closest_surface_point(const TriangleMesh& m, const Eigen::Vector3d& p) {
  double best = 1e300;
  SurfacePoint sp;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    int i = m.faces(f, 0), j = m.faces(f, 1), k = m.faces(f, 2);
    Eigen::Vector3d bary;
    Eigen::Vector3d q = closest_on_triangle(p, m.vertices.row(i), m.vertices.row(j), m.vertices.row(k), bary);
    double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      sp.position = q;
      sp.normal = (bary[0] * m.normals.row(i) + bary[1] * m.normals.row(j) + bary[2] * m.normals.row(k)).transpose();
    }
  }
  sp.normal.normalize();
  return sp;
}

double standard_normal(std::mt19937_64& rng) {  // Box-Muller: the same numbers on every platform
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double u1 = 1.0 - U(rng), u2 = U(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  double pos = q * (v.size() - 1);
  size_t i = static_cast<size_t>(pos);
  double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

int nearest_vertex(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  Eigen::Index best = 0;
  (mesh.vertices.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

StimulationRecords simulate_mapping(const TriangleMesh& cortex, const TriangleMesh& scalp, const coil::Coil& coil,
                                    const MappingSimulation& s) {
  if (s.hotspot_vertex < 0 || s.hotspot_vertex >= cortex.vertices.rows())
    throw InputError("hotspot vertex " + std::to_string(s.hotspot_vertex) + " is outside the cortex mesh (0.." +
                     std::to_string(cortex.vertices.rows() - 1) + ")");
  if (s.n_pulses < 3) throw InputError("--n must be at least 3 pulses");
  if (!(s.didt > 0) || !std::isfinite(s.didt))
    throw InputError("--didt must be a positive, finite dI/dt in A/s, got " + std::to_string(s.didt));
  if (!(s.noise >= 0) || !std::isfinite(s.noise))
    throw InputError("--noise must be >= 0 (sigma of the log-normal response noise), got " + std::to_string(s.noise));
  if (!(s.spread > 0) || !std::isfinite(s.spread)) throw InputError("--spread must be a positive radius in mm");
  if (!(s.yaw_jitter >= 0) || !std::isfinite(s.yaw_jitter)) throw InputError("--yaw-jitter must be >= 0 degrees");
  if (s.muscle.find_first_of(",\"\r\n") != std::string::npos)
    throw InputError(
        "--muscle: one response column name without commas or quotes (the simulator plants one "
        "muscle), got '" +
        s.muscle + "'");
  check_muscle_names({s.muscle}, "--muscle");
  require_count(s.n_pulses, limits::kMaxSimulatedSamples, "simulate mapping: --n", 3);
  require_magnitude(s.didt, limits::kMaxDidt, "simulate mapping: --didt", "A/s");
  require_finite(s.handle_angle, "simulate mapping: handle_angle");
  require_finite(s.mep_max, "simulate mapping: mep_max");
  if (scalp.faces.rows() == 0) throw InputError("the scalp mesh has no faces");
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Eigen::Vector3d h = cortex.vertices.row(s.hotspot_vertex);
  const SurfacePoint centre = closest_surface_point(scalp, h);
  // Tangent frame at the projection: t1 towards anterior, t2 completing it.
  Eigen::Vector3d anterior(0, 1, 0);
  Eigen::Vector3d t1 = (anterior - anterior.dot(centre.normal) * centre.normal).normalized();
  Eigen::Vector3d t2 = centre.normal.cross(t1);
  const double lateral_sign = h.x() < 0 ? -1.0 : 1.0;

  StimulationRecords r;
  r.muscles = {s.muscle};
  std::vector<double> field_at_hotspot;
  PointMatrix hp(1, 3);
  hp.row(0) = h.transpose();
  Eigen::Vector3d hn = cortex.normals.row(s.hotspot_vertex);
  for (int i = 0; i < s.n_pulses; ++i) {
    double rad = s.spread * std::sqrt(U(rng)), ang = 2 * M_PI * U(rng);
    Eigen::Vector3d target = centre.position + rad * (std::cos(ang) * t1 + std::sin(ang) * t2);
    SurfacePoint site = closest_surface_point(scalp, target);
    // The planner's tangential pose (planning/coil_target.h): gamma = 0 handle backwards, positive
    // gamma turns it laterally on the left hemisphere, so "45 deg to the midline, backwards and
    // laterally" is gamma = +45 on the left (x < 0) and -45 on the right; plus the yaw jitter.
    const double yaw = -lateral_sign * s.handle_angle + (2 * U(rng) - 1) * s.yaw_jitter;
    const Eigen::Matrix4d T = planning::tangential_pose(site.position, site.normal, {site.position, 0, yaw, 0, 0}).pose;
    r.poses.push_back(T);
    r.didt.push_back(s.didt);
    r.lines.push_back(i + 2);
    field::FieldRequest req;
    req.didt = s.didt;
    req.device = field::Device::Cpu;
    Eigen::Vector3d E = field::coil_field_cpu(coil, hp, T, req).row(0).transpose();
    double x = s.quantity == FieldQuantity::Normal       ? E.dot(hn)
               : s.quantity == FieldQuantity::Tangential ? (E - E.dot(hn) * hn).norm()
                                                         : E.norm();
    field_at_hotspot.push_back(x);
  }
  const double x50 = quantile(field_at_hotspot, 0.5);
  const double slope = std::max(1e-12, (quantile(field_at_hotspot, 0.75) - quantile(field_at_hotspot, 0.25)) / 4);
  r.responses.resize(s.n_pulses, 1);
  for (int i = 0; i < s.n_pulses; ++i) {
    double mep = s.mep_max / (1 + std::exp(-(field_at_hotspot[i] - x50) / slope));
    r.responses(i, 0) = mep * std::exp(s.noise * standard_normal(rng));
  }
  return r;
}

}  // namespace cm::mapping
