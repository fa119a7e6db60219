// Whole-coil evaluation: symmetry properties, pose handling, OpenCL (float) vs CPU (double),
// and the sampled grid vs the exact field.
#include <gtest/gtest.h>

#include <random>

#include "core/rigid_transform.h"
#include "field/coil_field.h"
#include "field/sampled_grid.h"
#include "opencl/opencl_runtime.h"

namespace {

using cm::PointMatrix;
using cm::coil::Coil;
using namespace cm::field;

// Concentric rings at z = 0, -6 (a small MCF-75-like coil).
Coil ring_coil() {
  Coil c;
  for (int layer = 0; layer < 2; ++layer)
    for (int t = 0; t < 5; ++t) c.rings.push_back({{0, 0, -6.0 * layer}, {0, 0, 1}, 8.0 + 5.0 * t, 1.0});
  return c;
}

// Planar figure-of-eight of segment polygons (wings at x = +-25 mm, opposite sense).
Coil segment_coil() {
  Coil c;
  const int N = 64;
  for (int wing = 0; wing < 2; ++wing) {
    double cx = wing ? 25 : -25, sense = wing ? 1 : -1;
    for (double r : {10.0, 15.0, 20.0})
      for (int i = 0; i < N; ++i) {
        double t0 = 2 * M_PI * i / N, t1 = 2 * M_PI * (i + 1) / N;
        c.segments.push_back({{cx + r * std::cos(t0), sense * r * std::sin(t0), 0},
                              {cx + r * std::cos(t1), sense * r * std::sin(t1), 0},
                              1.0});
      }
  }
  return c;
}

Coil dipole_coil() {
  Coil c;
  for (int i = 0; i < 40; ++i) {
    double t = 2 * M_PI * i / 40;
    c.dipoles.push_back({{20 * std::cos(t), 20 * std::sin(t), -2.0 - (i % 3)}, {0, 0, 1e-5 * (1 + i % 4)}});
  }
  return c;
}

// Points in z in [zmin, zmax] over a square, at least `clearance` from z = 0 winding plane
// (windings lie at z <= 0, so z >= clearance keeps 1 mm from every wire).
PointMatrix sample_points(int n, double half, double zmin, double zmax, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-half, half), Z(zmin, zmax);
  PointMatrix p(n, 3);
  for (int i = 0; i < n; ++i) p.row(i) << U(rng), U(rng), Z(rng);
  return p;
}

double max_relative_difference(const PointMatrix& a, const PointMatrix& b) {
  double worst = 0;
  for (int i = 0; i < a.rows(); ++i) worst = std::max(worst, (a.row(i) - b.row(i)).norm() / b.row(i).norm());
  return worst;
}

Eigen::Matrix4d some_pose() {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() << 12, -40, 65;
  return T;
}

FieldRequest request(Quantity q, Device d) {
  FieldRequest r;
  r.quantity = q;
  r.device = d;
  return r;
}

}  // namespace

TEST(CoilField, PlanarCoilHasNoNormalElectricField) {
  for (const Coil& c : {ring_coil(), segment_coil()}) {
    Coil planar = c;
    for (auto& r : planar.rings) r.centre.z() = 0;
    PointMatrix p = sample_points(500, 60, 1, 80, 1);
    PointMatrix E = coil_field_cpu(planar, p, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Cpu));
    for (int i = 0; i < p.rows(); ++i) EXPECT_LE(std::abs(E(i, 2)), 1e-12 * E.row(i).norm());
  }
}

TEST(CoilField, CircularCoilFieldIsAzimuthalAndVanishesOnTheAxis) {
  Coil c = ring_coil();
  PointMatrix p = sample_points(500, 60, -30, 80, 2);
  PointMatrix E = coil_field_cpu(c, p, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Cpu));
  for (int i = 0; i < p.rows(); ++i) {
    Eigen::Vector3d radial(p(i, 0), p(i, 1), 0);
    Eigen::Vector3d e = E.row(i);
    EXPECT_LE(std::abs(e.dot(radial.normalized())), 1e-12 * e.norm());
    EXPECT_LE(std::abs(e.z()), 1e-12 * e.norm());
  }
  PointMatrix axis(3, 3);
  axis << 0, 0, 5, 0, 0, 30, 0, 0, -20;
  PointMatrix Ea = coil_field_cpu(c, axis, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Cpu));
  EXPECT_EQ(Ea.norm(), 0.0);
}

TEST(CoilField, PoseMovesTheCoilRigidly) {
  Coil c = segment_coil();
  Eigen::Matrix4d T = some_pose();
  PointMatrix local = sample_points(200, 50, 2, 60, 3);
  PointMatrix world(local.rows(), 3);
  for (int i = 0; i < local.rows(); ++i)
    world.row(i) = (T.topLeftCorner<3, 3>() * local.row(i).transpose() + T.topRightCorner<3, 1>()).transpose();
  for (Quantity q : {Quantity::E, Quantity::B, Quantity::A}) {
    PointMatrix f_local = coil_field_cpu(c, local, Eigen::Matrix4d::Identity(), request(q, Device::Cpu));
    PointMatrix f_world = coil_field_cpu(c, world, T, request(q, Device::Cpu));
    PointMatrix f_moved =
        coil_field_cpu(cm::coil::transformed(c, T), world, Eigen::Matrix4d::Identity(), request(q, Device::Cpu));
    PointMatrix rotated = (T.topLeftCorner<3, 3>() * f_local.transpose()).transpose();
    EXPECT_LE(max_relative_difference(f_world, rotated), 1e-12);
    EXPECT_LE(max_relative_difference(f_moved, rotated), 1e-10);
  }
}

TEST(CoilField, ElectricFieldScalesWithMinusDidt) {
  Coil c = ring_coil();
  PointMatrix p = sample_points(20, 40, 5, 40, 4);
  FieldRequest rE = request(Quantity::E, Device::Cpu);
  rE.didt = 2.5e7;
  PointMatrix E = coil_field_cpu(c, p, Eigen::Matrix4d::Identity(), rE);
  PointMatrix A = coil_field_cpu(c, p, Eigen::Matrix4d::Identity(), request(Quantity::A, Device::Cpu));
  EXPECT_LE(max_relative_difference(E, -2.5e7 * A), 1e-15);
}

TEST(CoilField, OpenClMatchesCpuReferenceFor_EveryElementType) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Eigen::Matrix4d T = some_pose();
  for (const Coil& c : {ring_coil(), segment_coil(), dipole_coil()}) {
    // Coil-frame points >= 1 mm in front of the windings (and of the dipoles at z <= -2).
    PointMatrix local = sample_points(3000, 70, 1, 90, 5);
    PointMatrix world(local.rows(), 3);
    for (int i = 0; i < local.rows(); ++i)
      world.row(i) = (T.topLeftCorner<3, 3>() * local.row(i).transpose() + T.topRightCorner<3, 1>()).transpose();
    for (Quantity q : {Quantity::E, Quantity::B, Quantity::A}) {
      PointMatrix cpu = coil_field_cpu(c, world, T, request(q, Device::Cpu));
      PointMatrix gpu = coil_field_opencl(c, world, T, request(q, Device::OpenCL));
      EXPECT_LE(max_relative_difference(gpu, cpu), 1e-4)
          << quantity_name(q) << " coil with " << c.element_count() << " elements";
    }
  }
}

TEST(CoilField, AutoDeviceNeverAborts) {
  PointMatrix p = sample_points(10, 20, 5, 20, 6);
  PointMatrix E = coil_field(ring_coil(), p, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Auto));
  EXPECT_TRUE(E.allFinite());
}

// Trilinear error ~ h^2/8 |f''|: with h = 1.5 mm it stays within 1 % of |E| 10 mm or more
// from the windings (measured worst cases in docs/field-accuracy.md).
TEST(SampledGrid, WithinOnePercentOfExactTenMillimetresFromTheWindings) {
  for (const Coil& c : {ring_coil(), segment_coil()}) {
    GridSpec spec;
    spec.min = {-80, -80, 0};
    spec.max = {80, 80, 90};
    spec.spacing = 1.5;
    for (Device d : {Device::Cpu, Device::Auto}) {
      SampledGrid g = sample_coil_grid(c, spec, Quantity::E, d);
      PointMatrix p = sample_points(4000, 70, 10, 85, 7);
      Eigen::Matrix4d T = some_pose();
      PointMatrix world(p.rows(), 3);
      for (int i = 0; i < p.rows(); ++i)
        world.row(i) = (T.topLeftCorner<3, 3>() * p.row(i).transpose() + T.topRightCorner<3, 1>()).transpose();
      PointMatrix exact = coil_field_cpu(c, world, T, request(Quantity::E, Device::Cpu));
      PointMatrix sampled = grid_field(g, c, world, T, request(Quantity::E, d));
      // Relative to the local |E|, except where E itself nearly vanishes (the error is then
      // measured against 1 % of the largest |E| in the volume).
      double e_max = exact.rowwise().norm().maxCoeff(), worst = 0;
      for (int i = 0; i < p.rows(); ++i)
        worst = std::max(worst, (sampled.row(i) - exact.row(i)).norm() / std::max(exact.row(i).norm(), 0.01 * e_max));
      EXPECT_LE(worst, 0.01) << device_name(d);
    }
  }
}

TEST(SampledGrid, OutsideTheBoxFallsBackToTheExactField) {
  Coil c = ring_coil();
  GridSpec spec;
  spec.min = {-10, -10, 5};
  spec.max = {10, 10, 15};
  spec.spacing = 2;
  SampledGrid g = sample_coil_grid(c, spec, Quantity::E, Device::Cpu);
  PointMatrix p(2, 3);
  p << 40, 3, 20, -30, 5, 2;
  PointMatrix exact = coil_field_cpu(c, p, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Cpu));
  PointMatrix sampled = grid_field(g, c, p, Eigen::Matrix4d::Identity(), request(Quantity::E, Device::Cpu));
  EXPECT_LE(max_relative_difference(sampled, exact), 1e-15);
}

TEST(CoilField, OpenClSegmentPotentialMatchesCpuFarAndNearTheWindings) {
  // The device's far form of the segments' A (every lane of a work-item farther than 6.25 segment
  // lengths, in R1 + R2, from every segment) and its general form (work-items with a lane near a
  // winding) against the double reference: points 25-90 mm in front (far form), 1-3 mm (general),
  // and the two interleaved so that work-items mix them. Differences relative to max(|A|, 1 % of the
  // set's largest |A|): where the wings' potentials cancel, |A| is small and float's rounding of the
  // terms (~1e-7 of each) dominates any relative measure.
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  const Coil c = segment_coil();
  const PointMatrix far = sample_points(2000, 70, 25, 90, 8), near = sample_points(2000, 30, 1, 3, 9);
  PointMatrix mixed(4000, 3);
  for (int i = 0; i < 2000; ++i) mixed.row(2 * i) = far.row(i), mixed.row(2 * i + 1) = near.row(i);
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  for (const PointMatrix* p : std::vector<const PointMatrix*>{&far, &near, &mixed}) {
    const PointMatrix cpu = coil_field_cpu(c, *p, I, request(Quantity::A, Device::Cpu));
    const PointMatrix gpu = coil_field_opencl(c, *p, I, request(Quantity::A, Device::OpenCL));
    const double floor = 0.01 * cpu.rowwise().norm().maxCoeff();
    double worst = 0;
    for (int i = 0; i < cpu.rows(); ++i)
      worst = std::max(worst, (gpu.row(i) - cpu.row(i)).norm() / std::max(cpu.row(i).norm(), floor));
    EXPECT_LE(worst, 3e-5) << (p == &far ? "far" : p == &near ? "near" : "mixed");
  }
}

TEST(CoilField, OpenClDipolePotentialMatchesCpuForAnyCountAndAtADipole) {
  // The device's dipole loop computes each factor one dipole ahead (cm_coil_dipoles_A): 1, 2 and 40
  // dipoles against the double reference, at points that include two of the dipoles' positions (where
  // that dipole contributes exactly 0, the others their field); measured 3e-7, 2e-7 and 7.5e-6 of
  // max(|A|, 1 % of the largest).
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  const Coil all = dipole_coil();
  for (int n : {1, 2, 40}) {
    Coil c;
    c.dipoles.assign(all.dipoles.begin(), all.dipoles.begin() + n);
    PointMatrix p = sample_points(1000, 40, 2, 60, 10);
    p.row(3) = c.dipoles[0].position.transpose();
    p.row(500) = c.dipoles[n - 1].position.transpose();
    const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
    const PointMatrix cpu = coil_field_cpu(c, p, I, request(Quantity::A, Device::Cpu));
    const PointMatrix gpu = coil_field_opencl(c, p, I, request(Quantity::A, Device::OpenCL));
    ASSERT_TRUE(gpu.allFinite());
    if (n == 1) {
      EXPECT_EQ(gpu.row(3).norm(), 0.0);
    }
    const double floor = 0.01 * cpu.rowwise().norm().maxCoeff();
    double worst = 0;
    for (int i = 0; i < cpu.rows(); ++i)
      worst = std::max(worst, (gpu.row(i) - cpu.row(i)).norm() / std::max(cpu.row(i).norm(), floor));
    EXPECT_LE(worst, 2e-5) << n << " dipoles";
  }
}
