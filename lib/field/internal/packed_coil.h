#pragma once
// A coil flattened into the element arrays of kernels/coil_layout.h, in float for OpenCL or
// double for the CPU reference, and a sampled grid as the kernels' cm_grid. Internal to the
// modules that compile kernel headers (field, mapping).
#include <algorithm>
#include <cmath>
#include <vector>

#include "coil/coil.h"
#include "coil_layout.h"
#include "field/sampled_grid.h"
#include "grid_sample.h"
#include "ring_multipole.h"

namespace cm::field {

template <class Real>
struct PackedCoil {
  std::vector<Real> segments, rings, dipoles;  // CM_SEG_STRIDE reals per segment, CM_ELEMENT_STRIDE per ring, dipole
  int n_segments = 0, n_rings = 0, n_dipoles = 0;
};

template <class Real>
PackedCoil<Real> pack_coil(const coil::Coil& c) {
  PackedCoil<Real> p;
  p.n_segments = static_cast<int>(c.segments.size());
  p.n_rings = static_cast<int>(c.rings.size());
  p.n_dipoles = static_cast<int>(c.dipoles.size());
  // One zero element keeps every buffer non-empty (OpenCL forbids zero-sized buffers).
  p.segments.assign(CM_SEG_STRIDE * (p.n_segments + 1), Real(0));
  p.rings.assign(CM_ELEMENT_STRIDE * (p.n_rings + 1), Real(0));
  p.dipoles.assign(CM_ELEMENT_STRIDE * (p.n_dipoles + 1), Real(0));
  for (int i = p.n_segments - 1; i >= 0; --i) {  // backwards: a segment's run extends the next one's
    Real* e = &p.segments[CM_SEG_STRIDE * i];
    const auto& s = c.segments[i];
    for (int k = 0; k < 3; ++k) {
      e[CM_SEG_AX + k] = Real(s.a[k]);
      e[CM_SEG_BX + k] = Real(s.b[k]);
      e[CM_SEG_FX + k] = Real(1e-7 * s.weight * (s.b[k] - s.a[k]));
    }
    e[CM_SEG_W] = Real(s.weight);
    e[CM_SEG_L] = Real((s.b - s.a).norm());
    // Chained when the next segment starts exactly (in Real) where this one ends; runs stop at 2^24
    // segments, which float counts exactly.
    const Real* next = e + CM_SEG_STRIDE;
    const bool chained = i + 1 < p.n_segments && next[CM_SEG_AX] == e[CM_SEG_BX] && next[CM_SEG_AY] == e[CM_SEG_BY] &&
                         next[CM_SEG_AZ] == e[CM_SEG_BZ] && next[CM_SEG_RUN] < Real(1 << 24);
    e[CM_SEG_RUN] = chained ? next[CM_SEG_RUN] + Real(1) : Real(1);
  }
  for (int i = 0; i < p.n_rings; ++i) {
    Real* e = &p.rings[CM_ELEMENT_STRIDE * i];
    const auto& r = c.rings[i];
    Eigen::Vector3d n = r.normal.normalized();
    for (int k = 0; k < 3; ++k) {
      e[CM_RING_CX + k] = Real(r.centre[k]);
      e[CM_RING_NX + k] = Real(n[k]);
    }
    e[CM_RING_RADIUS] = Real(r.radius);
    e[CM_RING_W] = Real(r.weight);
  }
  for (int i = 0; i < p.n_dipoles; ++i) {
    Real* e = &p.dipoles[CM_ELEMENT_STRIDE * i];
    const auto& d = c.dipoles[i];
    for (int k = 0; k < 3; ++k) {
      e[CM_DIP_PX + k] = Real(d.position[k]);
      e[CM_DIP_MX + k] = Real(d.moment[k]);
    }
  }
  return p;
}

// The coil's rings grouped by common centre and unit normal (coaxial windings, e.g. one wing of a
// figure-of-eight), in the layout of kernels/ring_multipole.h: `rings` in group order (groups in the
// order of their first ring, rings in coil order within a group), and per group its record with the
// multipole moments and stopping bounds (computed in double). One zero record each when there are none.
template <class Real>
struct PackedRingGroups {
  std::vector<Real> rings, groups;  // CM_ELEMENT_STRIDE, CM_GROUP_STRIDE reals per ring, group
  int n_groups = 0;
};

template <class Real>
PackedRingGroups<Real> pack_ring_groups(const coil::Coil& c) {
  const PackedCoil<double> all = pack_coil<double>(c);
  auto same_axis = [&](int i, int j) {
    for (int k = 0; k < 6; ++k)
      if (all.rings[CM_ELEMENT_STRIDE * i + k] != all.rings[CM_ELEMENT_STRIDE * j + k]) return false;
    return true;
  };
  std::vector<std::vector<int>> members;
  for (int i = 0; i < all.n_rings; ++i) {
    size_t g = 0;
    while (g < members.size() && !same_axis(members[g][0], i)) ++g;
    if (g == members.size()) members.emplace_back();
    members[g].push_back(i);
  }
  PackedRingGroups<Real> p;
  p.n_groups = static_cast<int>(members.size());
  p.rings.assign(CM_ELEMENT_STRIDE * (all.n_rings + 1), Real(0));
  p.groups.assign(CM_GROUP_STRIDE * (p.n_groups + 1), Real(0));
  int next = 0;
  for (int g = 0; g < p.n_groups; ++g) {
    Real* rec = &p.groups[CM_GROUP_STRIDE * g];
    double amax = 0;
    for (int i : members[g]) amax = std::max(amax, all.rings[CM_ELEMENT_STRIDE * i + CM_RING_RADIUS]);
    for (int k = 0; k < 6; ++k) rec[CM_GROUP_CX + k] = Real(all.rings[CM_ELEMENT_STRIDE * members[g][0] + k]);
    rec[CM_GROUP_AMAX] = Real(amax);
    rec[CM_GROUP_FIRST] = Real(next);
    rec[CM_GROUP_COUNT] = Real(members[g].size());
    for (int i : members[g]) {
      for (int k = 0; k < CM_ELEMENT_STRIDE; ++k)
        p.rings[CM_ELEMENT_STRIDE * next + k] = Real(all.rings[CM_ELEMENT_STRIDE * i + k]);
      ++next;
    }
    // S_n = sum w (a / amax)^(2n+2), W_n the same with |w|; P = P^1_(2n+1)(0).
    auto sums = [&](int n, bool absolute) {
      double s = 0;
      for (int i : members[g]) {
        const double a = all.rings[CM_ELEMENT_STRIDE * i + CM_RING_RADIUS];
        const double w = all.rings[CM_ELEMENT_STRIDE * i + CM_RING_W];
        s += (absolute ? std::abs(w) : w) * std::pow(a / amax, 2 * n + 2);
      }
      return s;
    };
    const double W0 = sums(0, true);
    double P = 1;
    for (int n = 0; n < CM_RING_MOMENTS; ++n) {
      const double l = 2 * n + 1, P_next = -P * (2 * n + 3) / (2 * n + 2);
      Real* t = rec + CM_GROUP_TERMS + CM_GROUP_TERM_STRIDE * n;
      t[0] = Real(2e-7 * M_PI * P / (l * (l + 1)) * sums(n, false));  // mu0/2 c_n S_n
      t[1] = Real(W0 > 0 ? 3 * std::abs(P_next) * sums(n + 1, true) / W0 : 0.0);
      t[2] = Real((2 * l + 1) / l);
      t[3] = Real((l + 1) / l);
      t[4] = Real((2 * l + 3) / (l + 1));
      t[5] = Real((l + 2) / (l + 1));
      P = P_next;
    }
  }
  return p;
}

// The coil -> world pose as the 12 reals of CM_POSE_STRIDE (R row-major, then t).
template <class Real>
std::vector<Real> pack_pose(const Eigen::Matrix4d& T) {
  std::vector<Real> p(CM_POSE_STRIDE);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p[3 * r + c] = Real(T(r, c));
  for (int k = 0; k < 3; ++k) p[9 + k] = Real(T(k, 3));
  return p;
}

// Several poses, CM_POSE_STRIDE reals each (one per pulse of a session).
template <class Real>
std::vector<Real> pack_poses(const std::vector<Eigen::Matrix4d>& poses) {
  std::vector<Real> p;
  p.reserve(CM_POSE_STRIDE * poses.size());
  for (const auto& T : poses) {
    std::vector<Real> one = pack_pose<Real>(T);
    p.insert(p.end(), one.begin(), one.end());
  }
  return p;
}

// The grid as the kernels' cm_grid (kernels/grid_sample.h), for CPU code that samples it.
cm_grid kernel_grid(const SampledGrid& grid);

}  // namespace cm::field
