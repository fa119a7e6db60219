#include "coil/coil.h"

#include <cmath>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::coil {
namespace {

void check_point(const Eigen::Vector3d& p, const std::string& what) {
  require_coordinates(p.data(), 1, 3, limits::kMaxCoordinateMm, what);
}

// Returns whether the element carries current.
bool check_weight(double w, const std::string& what, const char* name) {
  require_magnitude(w, limits::kMaxCoilWeight, what + " " + name);
  return w != 0;
}

}  // namespace

void validate_coil(const Coil& c, const std::string& source) {
  const std::string where = source.empty() ? "coil" : source;
  if (c.potential) {
    const SampledPotential& p = *c.potential;
    if (c.element_count() > 0) throw InputError(where + ": a sampled coil cannot have current elements too");
    if (p.nx < 2 || p.ny < 2 || p.nz < 2 || !(p.spacing > 0) || !std::isfinite(p.spacing))
      throw InputError(where + ": a sampled grid needs >= 2 nodes per axis and a spacing > 0 mm");
    check_point(p.origin, where + ": grid origin");
    if (p.values.size() != 4 * size_t(p.nx) * size_t(p.ny) * size_t(p.nz))
      throw InputError(where + ": sampled grid holds " + std::to_string(p.values.size()) +
                       " floats, expected 4 per node");
    for (size_t i = 0; i < p.values.size(); ++i)
      if (!std::isfinite(p.values[i]))
        throw InputError(where + ": sampled grid node " + std::to_string(i / 4) + " is not finite");
    return;
  }
  if (c.element_count() == 0)
    throw InputError(where + ": the coil has no elements (expected segments, rings or dipoles)");
  require_count(double(c.element_count()), limits::kMaxCoilElements, where + ": number of coil elements");
  size_t carrying = 0;
  for (size_t i = 0; i < c.segments.size(); ++i) {
    const Segment& s = c.segments[i];
    const std::string what = where + ": segment " + std::to_string(i);
    check_point(s.a, what + " start");
    check_point(s.b, what + " end");
    carrying += check_weight(s.weight, what, "weight");
  }
  for (size_t i = 0; i < c.rings.size(); ++i) {
    const Ring& r = c.rings[i];
    const std::string what = where + ": ring " + std::to_string(i);
    check_point(r.centre, what + " centre");
    require_finite(r.normal.data(), 1, 3, what + " normal");
    if (!(r.normal.norm() > 0)) throw InputError(what + " normal is zero (expected the ring's axis)");
    require_magnitude(r.radius, limits::kMaxCoordinateMm, what + " radius", "mm");
    if (!(r.radius > 0)) throw InputError(what + " radius must be > 0 mm");
    carrying += check_weight(r.weight, what, "weight");
  }
  for (size_t i = 0; i < c.dipoles.size(); ++i) {
    const Dipole& d = c.dipoles[i];
    const std::string what = where + ": dipole " + std::to_string(i);
    check_point(d.position, what + " position");
    require_finite(d.moment.data(), 1, 3, what + " moment");
    carrying += check_weight(d.moment.norm(), what, "moment (norm)");
  }
  if (carrying == 0)
    throw InputError(where + ": every element has weight (or moment) 0, so the coil carries no current");
  if (c.didt_max) require_magnitude(*c.didt_max, limits::kMaxDidt, where + ": didt_max", "A/s");
}

void append(Coil& a, const Coil& b) {
  a.segments.insert(a.segments.end(), b.segments.begin(), b.segments.end());
  a.rings.insert(a.rings.end(), b.rings.begin(), b.rings.end());
  a.dipoles.insert(a.dipoles.end(), b.dipoles.begin(), b.dipoles.end());
}

Coil transformed(const Coil& coil, const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  Coil out = coil;
  for (auto& s : out.segments) {
    s.a = R * s.a + t;
    s.b = R * s.b + t;
  }
  for (auto& r : out.rings) {
    r.centre = R * r.centre + t;
    r.normal = R * r.normal;
  }
  for (auto& d : out.dipoles) {
    d.position = R * d.position + t;
    d.moment = R * d.moment;
  }
  return out;
}

}  // namespace cm::coil
