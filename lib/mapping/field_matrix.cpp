#include "mapping/field_matrix.h"

#include <cmath>

#include "coil_field_sum.h"
#include "core/input_error.h"
#include "field/internal/packed_coil.h"
#include "field_matrix_entry.h"
#include "grid_sample.h"
#include "ring_multipole.h"
#include "sphere_field.h"

namespace cm::mapping {

FieldQuantity parse_field_quantity(const std::string& s) {
  if (s == "magnitude") return FieldQuantity::Magnitude;
  if (s == "normal") return FieldQuantity::Normal;
  if (s == "tangential") return FieldQuantity::Tangential;
  throw InputError("unknown field quantity '" + s + "' (expected magnitude, normal or tangential)");
}

std::string field_quantity_name(FieldQuantity q) {
  return q == FieldQuantity::Magnitude ? "magnitude" : q == FieldQuantity::Normal ? "normal" : "tangential";
}

FieldMode parse_field_mode(const std::string& s) {
  if (s == "exact") return FieldMode::Exact;
  if (s == "grid") return FieldMode::Grid;
  throw InputError("unknown field mode '" + s + "' (expected exact or grid)");
}

std::string field_mode_name(FieldMode m) { return m == FieldMode::Exact ? "exact" : "grid"; }

FarField parse_far_field(const std::string& s) {
  if (s == "multipole") return FarField::Multipole;
  if (s == "direct") return FarField::Direct;
  throw InputError("unknown far-field evaluation '" + s + "' (expected multipole or direct)");
}

std::string far_field_name(FarField f) { return f == FarField::Multipole ? "multipole" : "direct"; }

field::GridSpec mapping_grid_spec(const PointsRef& vertices, const std::vector<Eigen::Matrix4d>& poses, double spacing,
                                  double max_nodes) {
  const Eigen::Vector3d limit_lo(-150, -150, 0), limit_hi(150, 150, 200);
  Eigen::Vector3d lo = limit_hi, hi = limit_lo;
  for (const auto& T : poses) {
    const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
      Eigen::Vector3d pc = Rt * (vertices.row(v).transpose() - t);
      lo = lo.cwiseMin(pc);
      hi = hi.cwiseMax(pc);
    }
  }
  field::GridSpec spec;
  spec.min = lo.cwiseMax(limit_lo).array() - 2 * spacing;
  spec.max = hi.cwiseMin(limit_hi).array() + 2 * spacing;
  spec.min.z() = std::max(spec.min.z(), 0.0);
  spec.spacing = spacing;
  if ((spec.max - spec.min).minCoeff() <= 0) {  // nothing inside the limits: a token grid
    spec.min = Eigen::Vector3d(0, 0, 0);
    spec.max = Eigen::Vector3d(2 * spacing, 2 * spacing, 2 * spacing);
  }
  auto nodes = [&](double h) {
    Eigen::Vector3d n = ((spec.max - spec.min) / h).array().ceil() + 1;
    return n.prod();
  };
  while (nodes(spec.spacing) > max_nodes) spec.spacing *= 1.1;
  return spec;
}

void field_matrix_cpu(const FieldMatrixInput& in, const PointsRef& vertices, const PointsRef& normals, double* X) {
  const field::PackedCoil<double> pc = field::pack_coil<double>(*in.coil);
  const field::PackedRingGroups<double> rg = field::pack_ring_groups<double>(*in.coil);
  const int far_field = in.far_field == FarField::Multipole ? 1 : 0;
  const long V = static_cast<long>(vertices.rows());
  const int n = static_cast<int>(in.poses.size());
  const std::vector<double> poses = field::pack_poses<double>(in.poses);
  const cm_grid g = in.grid ? field::kernel_grid(*in.grid) : cm_grid{};
  const int kind = static_cast<int>(in.quantity);
  const bool sphere = !in.spheres.empty();
  const std::vector<double> centres =
      sphere ? field::sphere_centres_in_coil(in.spheres, in.poses) : std::vector<double>();
  // Small matrices on one thread: OpenMP's fork and join cost milliseconds on a loaded machine.
#pragma omp parallel for schedule(static) if (V * n >= 65536)
  for (long v = 0; v < V; ++v) {
    cm_vec3 p = cm_v(vertices(v, 0), vertices(v, 1), vertices(v, 2));
    cm_vec3 nrm = cm_v(normals(v, 0), normals(v, 1), normals(v, 2));
    for (int i = 0; i < n; ++i) {
      const double* pose = poses.data() + CM_POSE_STRIDE * i;
      cm_vec3 q = cm_world_to_coil(pose, p);
      cm_vec3 a;
      if (sphere) {
        const double* c = centres.data() + 3 * i;
        a = cm_coil_sphere_A_at(q, c[0], c[1], c[2], pc.segments.data(), pc.n_segments, pc.rings.data(), pc.n_rings,
                                pc.dipoles.data(), pc.n_dipoles);
      } else if (!in.grid || !cm_grid_sample(g, in.grid->values.data(), q, &a))
        a = cm_coil_A_far_field(q, pc.segments.data(), pc.n_segments, pc.rings.data(), pc.n_rings, pc.dipoles.data(),
                                pc.n_dipoles, rg.rings.data(), rg.groups.data(), rg.n_groups, far_field);
      X[static_cast<long>(i) * V + v] = cm_field_quantity(cm_scale(a, -in.didt[i]), cm_rotate_to_coil(pose, nrm), kind);
    }
  }
}

}  // namespace cm::mapping
