#include "coil/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::coil {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("coil generator: " + what);
}

std::string g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<double> ring_radii(int turns, double inner, double outer) {
  std::vector<double> r;
  r.reserve(size_t(std::max(turns, 0)));
  for (int i = 0; i < turns; ++i) r.push_back(turns == 1 ? inner : inner + (outer - inner) * i / (turns - 1));
  return r;
}

void check_common(double turns, double inner, double outer, int layers, double spacing) {
  require(turns >= 1, "turns must be >= 1 (got " + g(turns) + ")");
  require(inner >= 0 && outer >= inner,
          "need 0 <= inner_radius <= outer_radius (got " + g(inner) + ", " + g(outer) + " mm)");
  require(layers >= 1, "layers must be >= 1 (got " + std::to_string(layers) + ")");
  require(spacing >= 0, "layer_spacing must be >= 0 mm (got " + g(spacing) + ")");
}

// The number of elements a generator would make (a double, so 1e9 turns or an overflowing product
// is caught before any allocation), bounded by limits::kMaxCoilElements.
void check_element_count(double count, const std::string& product) {
  require_count(count, limits::kMaxCoilElements, "coil generator: " + product + " (the number of coil elements)", 1);
}

void check_rings(double turns, double inner) {
  require(turns == std::floor(turns), "turns must be a whole number for concentric rings (got " + g(turns) + ")");
  require(inner > 0, "inner_radius must be > 0 for rings (got " + g(inner) + ")");
}

// Closed polygon of n points on a circle, counter-clockwise about +z, starting at angle 0.
void add_ring_polyline(Coil& c, const Eigen::Vector3d& centre, double radius, int n) {
  Eigen::Vector3d prev = centre + Eigen::Vector3d(radius, 0, 0);
  for (int k = 1; k <= n; ++k) {
    double t = 2.0 * M_PI * (k % n) / n;
    Eigen::Vector3d p = centre + Eigen::Vector3d(radius * std::cos(t), radius * std::sin(t), 0);
    if (k == n) p = centre + Eigen::Vector3d(radius, 0, 0);  // close exactly
    c.segments.push_back({prev, p, 1.0});
    prev = p;
  }
}

// One wing about the origin, counter-clockwise about +z; rings as polylines when n_polygon > 0.
Coil wing(const Figure8Params& p, int n_polygon) {
  if (p.wing == "spiral") {
    SpiralParams s;
    s.turns = p.turns;
    s.inner_radius = p.inner_radius;
    s.outer_radius = p.outer_radius;
    s.points_per_turn = p.points_per_turn;
    s.layers = p.layers;
    s.layer_spacing = p.layer_spacing;
    s.z = p.z;
    return spiral_coil(s);
  }
  require(p.wing == "rings", "wing must be 'rings' or 'spiral' (got '" + p.wing + "')");
  ConcentricParams c;
  c.layers = p.layers;
  c.turns = static_cast<int>(p.turns);
  c.inner_radius = p.inner_radius;
  c.outer_radius = p.outer_radius;
  c.layer_spacing = p.layer_spacing;
  c.z = p.z;
  check_rings(p.turns, p.inner_radius);
  Coil rings = concentric_coil(c);
  if (n_polygon <= 0) return rings;
  Coil poly;
  for (const auto& r : rings.rings) add_ring_polyline(poly, r.centre, r.radius, n_polygon);
  return poly;
}

Coil shifted(const Coil& c, double dx) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(0, 3) = dx;
  return transformed(c, T);
}

void check_figure8(const Figure8Params& p) {
  check_common(p.turns, p.inner_radius, p.outer_radius, p.layers, p.layer_spacing);
  require(p.separation > 0, "separation must be > 0 mm (got " + g(p.separation) + ")");
  require(p.points_per_turn >= 8, "points_per_turn must be >= 8 (got " + std::to_string(p.points_per_turn) + ")");
  // Two wings; rings of the angled coil become polylines of points_per_turn segments (plus the
  // fold crossings), spiral wings are polylines anyway.
  check_element_count(2.0 * p.layers * p.turns * (p.wing == "spiral" ? p.points_per_turn : 1),
                      "2 wings x layers x turns" + std::string(p.wing == "spiral" ? " x points_per_turn" : ""));
}

std::string figure8_params_text(const Figure8Params& p) {
  return "wing=" + p.wing + ", layers=" + std::to_string(p.layers) + ", turns=" + g(p.turns) +
         ", inner_radius=" + g(p.inner_radius) + ", outer_radius=" + g(p.outer_radius) +
         ", layer_spacing=" + g(p.layer_spacing) + ", separation=" + g(p.separation) +
         (p.wing == "spiral" ? ", points_per_turn=" + std::to_string(p.points_per_turn) : "") + ", z=" + g(p.z);
}

// Rotates the part of a wing beyond the fold line x = fold_x (outward: sign of x - fold_x that
// is folded) upwards by angle a about that line; crossing points are inserted first.
Coil folded(const Coil& c, double fold_x, double outward, double a) {
  // Points within 1e-9 mm of the fold line count as on it (cos(pi/2) is not exactly 0), so
  // no sliver segments appear there.
  const double eps = 1e-9;
  auto depth = [&](const Eigen::Vector3d& q) {
    double d = outward * (q.x() - fold_x);
    return std::abs(d) < eps ? 0.0 : d;
  };
  auto fold = [&](Eigen::Vector3d q) {
    double d = depth(q);
    if (d == 0) q.x() = fold_x;
    if (d <= 0) return q;
    q.x() = fold_x + outward * d * std::cos(a);
    q.z() -= d * std::sin(a);
    return q;
  };
  Coil out;
  for (const auto& s : c.segments) {
    double da = depth(s.a), db = depth(s.b);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      Eigen::Vector3d m = s.a + (s.b - s.a) * (da / (da - db));
      m.x() = fold_x;  // exactly on the fold line
      out.segments.push_back({fold(s.a), m, s.weight});
      out.segments.push_back({m, fold(s.b), s.weight});
    } else {
      out.segments.push_back({fold(s.a), fold(s.b), s.weight});
    }
  }
  return out;
}

}  // namespace

Coil mirrored_x(const Coil& coil) {
  Coil out = coil;
  auto point = [](Eigen::Vector3d p) {
    p.x() = -p.x();
    return p;
  };
  auto axial = [](Eigen::Vector3d v) {
    v.y() = -v.y();
    v.z() = -v.z();
    return v;
  };
  for (auto& s : out.segments) {
    s.a = point(s.a);
    s.b = point(s.b);
  }
  for (auto& r : out.rings) {
    r.centre = point(r.centre);
    r.normal = axial(r.normal);
  }
  for (auto& d : out.dipoles) {
    d.position = point(d.position);
    d.moment = axial(d.moment);
  }
  return out;
}

Coil concentric_coil(const ConcentricParams& p) {
  check_common(p.turns, p.inner_radius, p.outer_radius, p.layers, p.layer_spacing);
  check_rings(p.turns, p.inner_radius);
  check_element_count(double(p.layers) * p.turns, "layers x turns");
  Coil c;
  for (int l = 0; l < p.layers; ++l)
    for (double r : ring_radii(p.turns, p.inner_radius, p.outer_radius))
      c.rings.push_back({Eigen::Vector3d(0, 0, p.z - l * p.layer_spacing), Eigen::Vector3d(0, 0, 1), r, 1.0});
  c.name = "concentric " + std::to_string(p.layers) + " x " + std::to_string(p.turns) + " rings, r " +
           g(p.inner_radius) + "-" + g(p.outer_radius) + " mm";
  c.source = "corticomap generator concentric(layers=" + std::to_string(p.layers) +
             ", turns=" + std::to_string(p.turns) + ", inner_radius=" + g(p.inner_radius) +
             ", outer_radius=" + g(p.outer_radius) + ", layer_spacing=" + g(p.layer_spacing) + ", z=" + g(p.z) + ")";
  validate_coil(c, "coil generator concentric");
  return c;
}

Coil spiral_coil(const SpiralParams& p) {
  check_common(p.turns, p.inner_radius, p.outer_radius, p.layers, p.layer_spacing);
  require(p.points_per_turn >= 8, "points_per_turn must be >= 8 (got " + std::to_string(p.points_per_turn) + ")");
  check_element_count(double(p.layers) * std::round(p.turns * p.points_per_turn), "layers x turns x points_per_turn");
  const long n = std::lround(p.turns * p.points_per_turn);
  const double t_end = 2.0 * M_PI * p.turns;
  Coil c;
  for (int l = 0; l < p.layers; ++l) {
    const double z = p.z - l * p.layer_spacing;
    auto at = [&](long k) {
      double t = t_end * k / n;
      double r = p.inner_radius + (p.outer_radius - p.inner_radius) * t / t_end;
      return Eigen::Vector3d(r * std::cos(t), r * std::sin(t), z);
    };
    Eigen::Vector3d prev = at(0);
    for (long k = 1; k <= n; ++k) {
      Eigen::Vector3d q = at(k);
      c.segments.push_back({prev, q, 1.0});
      prev = q;
    }
  }
  c.name = "spiral " + g(p.turns) + " turns, r " + g(p.inner_radius) + "-" + g(p.outer_radius) + " mm";
  c.source = "corticomap generator spiral(turns=" + g(p.turns) + ", inner_radius=" + g(p.inner_radius) +
             ", outer_radius=" + g(p.outer_radius) + ", points_per_turn=" + std::to_string(p.points_per_turn) +
             ", layers=" + std::to_string(p.layers) + ", layer_spacing=" + g(p.layer_spacing) + ", z=" + g(p.z) + ")";
  validate_coil(c, "coil generator spiral");
  return c;
}

Coil figure8_coil(const Figure8Params& p) {
  check_figure8(p);
  Coil right = shifted(wing(p, 0), p.separation / 2);
  Coil c = mirrored_x(right);
  append(c, right);
  c.name = "figure-of-eight 2 x " + g(p.turns) + (p.wing == "spiral" ? " spiral turns" : " rings") + ", r " +
           g(p.inner_radius) + "-" + g(p.outer_radius) + " mm, centres " + g(p.separation) + " mm apart";
  c.source = "corticomap generator figure8(" + figure8_params_text(p) + ")";
  validate_coil(c, "coil generator figure8");
  return c;
}

Coil angled_figure8_coil(const AngledFigure8Params& p) {
  check_figure8(p);
  require(p.inclination >= 0 && p.inclination < 90,
          "inclination must be in [0, 90) degrees (got " + g(p.inclination) + ")");
  check_element_count(2.0 * p.layers * p.turns * p.points_per_turn, "2 wings x layers x turns x points_per_turn");
  const double a = p.inclination * M_PI / 180.0;
  Coil right = folded(shifted(wing(p, p.points_per_turn), p.separation / 2), p.separation / 2, +1.0, a);
  Coil c = mirrored_x(right);
  append(c, right);
  c.name = "angled figure-of-eight 2 x " + g(p.turns) + (p.wing == "spiral" ? " spiral turns" : " windings") + ", r " +
           g(p.inner_radius) + "-" + g(p.outer_radius) + " mm, centres " + g(p.separation) +
           " mm apart, wings inclined " + g(p.inclination) + " deg";
  c.source = "corticomap generator angled_figure8(" + figure8_params_text(p) + ", inclination=" + g(p.inclination) +
             ", points_per_turn=" + std::to_string(p.points_per_turn) + ")";
  validate_coil(c, "coil generator angled_figure8");
  return c;
}

Coil labelled(Coil coil, const std::optional<std::string>& name, const std::optional<std::string>& source,
              std::optional<double> didt_max, const std::string& didt_what) {
  if (name) coil.name = *name;
  if (source) coil.source = *source;
  if (didt_max && !(*didt_max > 0)) throw InputError(didt_what + " must be a positive dI/dt in A/s");
  if (didt_max) coil.didt_max = didt_max;
  return coil;
}

}  // namespace cm::coil
