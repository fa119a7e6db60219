#include "coil/coil_info.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace cm::coil {

CoilInfo coil_info(const Coil& coil) {
  CoilInfo info;
  info.name = coil.name;
  info.source = coil.source;
  info.segments = coil.segments.size();
  info.rings = coil.rings.size();
  info.dipoles = coil.dipoles.size();
  info.didt_max = coil.didt_max;
  info.notes = coil.notes;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  auto grow = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
    lo = lo.cwiseMin(p - half);
    hi = hi.cwiseMax(p + half);
  };
  for (const auto& s : coil.segments) {
    double len = (s.b - s.a).norm();
    info.wire_length += len;
    info.ampere_turn_length += std::abs(s.weight) * len;
    grow(s.a, Eigen::Vector3d::Zero());
    grow(s.b, Eigen::Vector3d::Zero());
  }
  for (const auto& r : coil.rings) {
    double len = 2.0 * M_PI * r.radius;
    info.wire_length += len;
    info.ampere_turn_length += std::abs(r.weight) * len;
    // A circle of radius r with unit normal n extends r * sqrt(1 - n_i^2) along axis i.
    Eigen::Vector3d n = r.normal.normalized();
    Eigen::Vector3d half = (Eigen::Vector3d::Ones() - n.cwiseProduct(n)).cwiseMax(0.0).cwiseSqrt() * r.radius;
    grow(r.centre, half);
  }
  for (const auto& d : coil.dipoles) {
    grow(d.position, Eigen::Vector3d::Zero());
    info.dipole_moment_sum += d.moment;
  }
  if (coil.element_count() > 0) {
    info.bbox_min = lo;
    info.bbox_max = hi;
  }
  if (coil.potential) {  // a sampled coil: the box of its grid
    const SampledPotential& p = *coil.potential;
    info.bbox_min = p.origin;
    info.bbox_max = p.origin + p.spacing * Eigen::Vector3d(p.nx - 1, p.ny - 1, p.nz - 1);
  }
  return info;
}

namespace {
std::string g(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
std::string v3(const Eigen::Vector3d& p) { return "(" + g(p.x()) + ", " + g(p.y()) + ", " + g(p.z()) + ")"; }
}  // namespace

std::string coil_info_text(const CoilInfo& info) {
  std::ostringstream out;
  out << "name:        " << info.name << "\n";
  out << "source:      " << (info.source.empty() ? "(not stated)" : info.source) << "\n";
  out << "elements:    " << info.segments << " segments, " << info.rings << " rings, " << info.dipoles << " dipoles\n";
  out << "wire length: " << g(info.wire_length) << " mm of filament, " << g(info.ampere_turn_length)
      << " mm weighted by turns (|weight|)\n";
  out << "bounding box (mm): min " << v3(info.bbox_min) << "  max " << v3(info.bbox_max) << "  size "
      << v3(info.bbox_max - info.bbox_min) << "\n";
  if (info.dipoles) out << "dipole moment sum: " << v3(info.dipole_moment_sum) << " A*m^2 per A\n";
  out << "dIdt max:    "
      << (info.didt_max ? g(*info.didt_max) + " A/s (" + g(*info.didt_max / 1e6) + " A/us)" : "unknown") << "\n";
  for (const auto& n : info.notes) out << "note:        " << n << "\n";
  return out.str();
}

void to_json(nlohmann::json& j, const CoilInfo& info) {
  auto arr = [](const Eigen::Vector3d& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); };
  j = nlohmann::json::object();
  j["name"] = info.name;
  j["source"] = info.source;
  j["segments"] = info.segments;
  j["rings"] = info.rings;
  j["dipoles"] = info.dipoles;
  j["wire_length_mm"] = info.wire_length;
  j["ampere_turn_length_mm"] = info.ampere_turn_length;
  j["bbox_mm"] = {{"min", arr(info.bbox_min)}, {"max", arr(info.bbox_max)}};
  j["dipole_moment_sum"] = arr(info.dipole_moment_sum);
  j["didt_max"] = info.didt_max ? nlohmann::json(*info.didt_max) : nlohmann::json(nullptr);
  j["notes"] = info.notes;
}

}  // namespace cm::coil
