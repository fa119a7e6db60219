// The spherical head model (kernels/sphere_field.h, field/head_model.h): properties of the total E
// in a spherical conductor, the closed form for dipoles against the Poincare-gauge quadrature,
// the quadrature for segments and rings against a fine-dipole reference (a current loop is a
// sheet of dipoles), OpenCL (float) vs CPU (double), the sphere fit, and bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/input_error.h"
#include "field/coil_field.h"
#include "field/head_model.h"
#include "field/internal/packed_coil.h"
#include "field/sampled_grid.h"
#include "field/sphere_fit.h"
#include "opencl/opencl_runtime.h"
#include "sphere_field.h"

namespace {

using cm::PointMatrix;
using cm::coil::Coil;
using namespace cm::field;

// The sphere of these tests, in the coil frame (= world frame with the identity pose): centre 80 mm
// below the coil origin, radius 78 mm (the coil's windings at z <= 0 stay outside).
HeadModel test_sphere(double radius = 78) {
  HeadModel m;
  m.kind = HeadModelKind::Sphere;
  m.sphere.centre = Eigen::Vector3d(3, -2, 80);
  m.sphere.radius = radius;
  return m;
}

FieldRequest sphere_request(Device d, double radius = 78) {
  FieldRequest r;
  r.device = d;
  r.head_model = test_sphere(radius);
  return r;
}

// Points inside test_sphere(), depth mm below its surface (a random depth in [depth, 50] when
// random_depth), within 30 degrees of the axis through the coil origin (under the coil).
PointMatrix inside_points(int n, unsigned seed, double depth = 5, bool random_depth = true) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1), D(depth, 50);
  const HeadModel m = test_sphere();
  PointMatrix p(n, 3);
  for (int i = 0; i < n;) {
    const Eigen::Vector3d u(U(rng), U(rng), U(rng));
    if (u.norm() > 1 || u.norm() < 0.1 || -u.z() / u.norm() < std::cos(M_PI / 6)) continue;
    p.row(i++) = (m.sphere.centre + (m.sphere.radius - (random_depth ? D(rng) : depth)) * u.normalized()).transpose();
  }
  return p;
}

Coil dipole_coil() {
  Coil c;
  for (int i = 0; i < 60; ++i) {
    double t = 2 * M_PI * i / 60;
    c.dipoles.push_back({{30 * std::cos(t) + (i % 2 ? 20 : -20), 25 * std::sin(t), -3.0 - (i % 3)},
                         {1e-6 * (i % 5), -2e-6, 1e-5 * (1 + i % 4)}});
  }
  return c;
}

// Two square loops of side 40 mm at z = -3 mm, wings at x = +-22 mm, opposite sense (a square
// figure-of-eight), as 4 segments each.
Coil square_eight() {
  Coil c;
  for (int wing = 0; wing < 2; ++wing) {
    const double cx = wing ? 22 : -22, s = wing ? 1 : -1, h = 20, z = -3;
    Eigen::Vector3d v[4] = {{cx - h, -h, z}, {cx + h, -h, z}, {cx + h, h, z}, {cx - h, h, z}};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = v[k], b = v[(k + 1) % 4];
      c.segments.push_back({s > 0 ? a : b, s > 0 ? b : a, 1.0});
    }
  }
  return c;
}

// The loop currents of square_eight as fine dipole sheets: cell centres of an h-mm grid, moment
// I dA n (counter-clockwise about +z for the right wing).
Coil square_eight_dipoles(double h) {
  Coil c;
  const int n = static_cast<int>(std::lround(40 / h));
  for (int wing = 0; wing < 2; ++wing) {
    const double cx = wing ? 22 : -22, s = wing ? 1 : -1;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        c.dipoles.push_back({{cx - 20 + (i + 0.5) * h, -20 + (j + 0.5) * h, -3}, {0, 0, s * h * h * 1e-6}});
  }
  return c;
}

// A MagStim-like figure-of-eight of 3 rings per wing at z = -2 mm, tilted slightly.
Coil ring_eight() {
  Coil c;
  for (int wing = 0; wing < 2; ++wing)
    for (double r : {12.0, 20.0, 28.0})
      c.rings.push_back(
          {{wing ? 30.0 : -30.0, 0, -2}, Eigen::Vector3d(wing ? 0.1 : -0.1, 0, 1).normalized(), r, wing ? 1.0 : -1.0});
  return c;
}

// Its rings as polar dipole sheets (midpoint rule in radius and angle), in each ring's plane.
Coil ring_eight_dipoles(int nr, int nt) {
  Coil c;
  for (const auto& ring : ring_eight().rings) {
    const Eigen::Vector3d n = ring.normal.normalized();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const double dr = ring.radius / nr, dt = 2 * M_PI / nt;
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nt; ++j) {
        const double r = (i + 0.5) * dr, t = (j + 0.5) * dt;
        c.dipoles.push_back(
            {ring.centre + r * (std::cos(t) * u + std::sin(t) * v), n * (ring.weight * r * dr * dt * 1e-6)});
      }
  }
  return c;
}

// The largest |E - ref| per point relative to |ref| at that point, and relative to max |ref|.
std::pair<double, double> errors(const PointMatrix& e, const PointMatrix& ref) {
  const Eigen::VectorXd d = (e - ref).rowwise().norm(), n = ref.rowwise().norm();
  return {(d.array() / n.array()).maxCoeff(), d.maxCoeff() / n.maxCoeff()};
}

TEST(SphereField, RadialComponentVanishesInside) {
  const PointMatrix p = inside_points(400, 1);
  const Eigen::Vector3d c = test_sphere().sphere.centre;
  std::vector<Device> devices{Device::Cpu};
  if (cm::opencl::available()) devices.push_back(Device::OpenCL);
  for (const Coil& coil : {dipole_coil(), square_eight(), ring_eight()})
    for (Device d : devices) {
      const PointMatrix E = coil_field(coil, p, Eigen::Matrix4d::Identity(), sphere_request(d));
      double worst = 0;
      for (int i = 0; i < p.rows(); ++i) {
        const Eigen::Vector3d rhat = (p.row(i).transpose() - c).normalized();
        worst = std::max(worst, std::abs(E.row(i).dot(rhat)) / E.row(i).norm());
      }
      // Double: rounding of r.(r x m); float: ~10 ulp of the components.
      EXPECT_LT(worst, d == Device::Cpu ? 1e-12 : 2e-6) << device_name(d) << " " << coil.element_count();
    }
}

TEST(SphereField, DoesNotDependOnTheRadiusInside) {
  const PointMatrix p = inside_points(100, 2, 20);
  for (const Coil& coil : {dipole_coil(), ring_eight()}) {
    const PointMatrix a = coil_field(coil, p, Eigen::Matrix4d::Identity(), sphere_request(Device::Cpu, 78));
    const PointMatrix b = coil_field(coil, p, Eigen::Matrix4d::Identity(), sphere_request(Device::Cpu, 60));
    ASSERT_LT((p.rowwise() - test_sphere().sphere.centre.transpose()).rowwise().norm().maxCoeff(), 60);
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  }
}

// Axisymmetric sources on the axis through the centre induce no surface charge (their air E is
// azimuthal, tangential to every sphere about the centre): the sphere's E is the air E.
TEST(SphereField, CoaxialSourcesEqualTheAirField) {
  HeadModel m = test_sphere();
  m.sphere.centre = Eigen::Vector3d(0, 0, 80);
  Coil ring, dip;
  ring.rings.push_back({{0, 0, -4}, {0, 0, 1}, 25.0, 3.0});
  dip.dipoles.push_back({{0, 0, -4}, {0, 0, 2e-4}});
  const PointMatrix p = inside_points(200, 3);
  FieldRequest air, sph;
  air.device = sph.device = Device::Cpu;
  sph.head_model = m;
  for (const Coil& c : {ring, dip}) {
    auto [per_point, of_max] =
        errors(coil_field(c, p, Eigen::Matrix4d::Identity(), sph), coil_field(c, p, Eigen::Matrix4d::Identity(), air));
    EXPECT_LT(per_point, c.rings.empty() ? 1e-13 : 1e-9) << c.element_count();
  }
}

// The closed form for dipoles and the Poincare-gauge quadrature of their B are independent
// derivations of the same field.
TEST(SphereField, DipoleClosedFormEqualsTheQuadratureOfB) {
  const Coil coil = dipole_coil();
  const PackedCoil<double> pc = pack_coil<double>(coil);
  const Eigen::Vector3d c = test_sphere().sphere.centre;
  const PointMatrix p = inside_points(200, 4);
  double worst = 0;
  for (int i = 0; i < p.rows(); ++i) {
    const cm_vec3 r = cm_v(p(i, 0), p(i, 1), p(i, 2));
    const cm_vec3 closed = cm_coil_sphere_A_at(r, c.x(), c.y(), c.z(), pc.segments.data(), 0, pc.rings.data(), 0,
                                               pc.dipoles.data(), pc.n_dipoles);
    const cm_vec3 quad = cm_sphere_A_quadrature(r, cm_v(c.x(), c.y(), c.z()), pc.segments.data(), 0, pc.rings.data(), 0,
                                                pc.dipoles.data(), pc.n_dipoles);
    const cm_vec3 d = cm_sub(closed, quad);
    worst = std::max(worst, std::sqrt(cm_dot(d, d) / cm_dot(closed, closed)));
  }
  EXPECT_LT(worst, 1e-6);  // measured 2e-8 (5 mm deep points are the hardest for the quadrature)
}

// Segments and rings by the quadrature against the same coils as fine dipole sheets (closed form):
// the error the documentation states (docs/field-accuracy.md, Spherical head model).
TEST(SphereField, SegmentsAndRingsMatchAFineDipoleReference) {
  const FieldRequest r = sphere_request(Device::Cpu);
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  for (double depth : {5.0, 10.0, 20.0, 40.0}) {
    const PointMatrix p = inside_points(100, 5, depth, false);
    auto [seg_pp, seg_max] =
        errors(coil_field(square_eight(), p, I, r), coil_field(square_eight_dipoles(0.5), p, I, r));
    auto [ring_pp, ring_max] =
        errors(coil_field(ring_eight(), p, I, r), coil_field(ring_eight_dipoles(100, 360), p, I, r));
    std::printf("depth %4.0f mm: segments %.2e per point, %.2e of max; rings %.2e per point, %.2e of max\n", depth,
                seg_pp, seg_max, ring_pp, ring_max);
    EXPECT_LT(seg_max, 1e-2);
    EXPECT_LT(ring_max, 1e-2);
    if (depth >= 10) {
      EXPECT_LT(seg_pp, 1e-2);
      EXPECT_LT(ring_pp, 1e-2);
    }
  }
}

TEST(SphereField, OpenCLMatchesTheCpuReference) {
  if (!cm::opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  const PointMatrix p = inside_points(1000, 6);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topRightCorner<3, 1>() << 5, -3, 2;  // a pose: the sphere moves with the points (world frame)
  HeadModel m = test_sphere();
  for (const Coil& coil : {dipole_coil(), square_eight(), ring_eight()}) {
    FieldRequest cpu, gpu;
    cpu.device = Device::Cpu;
    gpu.device = Device::OpenCL;
    PointMatrix q = p.rowwise() + T.topRightCorner<3, 1>().transpose();
    cpu.head_model = gpu.head_model = m;
    cpu.head_model.sphere.centre = gpu.head_model.sphere.centre = m.sphere.centre + T.topRightCorner<3, 1>();
    const PointMatrix a = coil_field(coil, q, T, cpu), b = coil_field(coil, q, T, gpu);
    EXPECT_LT(errors(b, a).second, 1e-4) << coil.element_count();
  }
}

TEST(SphereField, BadInputIsRefused) {
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  PointMatrix outside(2, 3);
  outside << 0, 0, 20, 3, -2, 170;  // row 1 is 90 mm from the centre
  EXPECT_THROW(coil_field(dipole_coil(), outside, I, sphere_request(Device::Cpu)), cm::InputError);
  try {
    coil_field(dipole_coil(), outside, I, sphere_request(Device::Cpu));
  } catch (const cm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
  }
  const PointMatrix p = inside_points(10, 7);
  EXPECT_THROW(coil_field(dipole_coil(), p, I, sphere_request(Device::Cpu, 0.0)), cm::InputError);
  EXPECT_THROW(coil_field(dipole_coil(), p, I, sphere_request(Device::Cpu, -5.0)), cm::InputError);
  EXPECT_THROW(coil_field(dipole_coil(), p, I, sphere_request(Device::Cpu, std::nan(""))), cm::InputError);
  // The coil inside the sphere (radius 85 reaches z = -5 under the centre).
  EXPECT_THROW(coil_field(ring_eight(), p, I, sphere_request(Device::Cpu, 85)), cm::InputError);
  FieldRequest b = sphere_request(Device::Cpu);
  b.quantity = Quantity::B;
  EXPECT_THROW(coil_field(dipole_coil(), p, I, b), cm::InputError);
  const SampledGrid g =
      sample_coil_grid(dipole_coil(), GridSpec{{-20, -20, 0}, {20, 20, 20}, 2.0}, Quantity::E, Device::Cpu);
  EXPECT_THROW(grid_field(g, dipole_coil(), p, I, sphere_request(Device::Cpu)), cm::InputError);
  EXPECT_THROW(parse_head_model("spheres"), cm::InputError);
  EXPECT_EQ(parse_head_model(head_model_name(HeadModelKind::Sphere)), HeadModelKind::Sphere);
}

TEST(SphereFit, RecoversAKnownSphereFromACap) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> N(0, 1);
  const Eigen::Vector3d c(4, -7, 35);
  const double R = 88;
  PointMatrix p(3000, 3);
  int k = 0;
  while (k < p.rows()) {  // the upper half only, as a scalp
    Eigen::Vector3d u(N(rng), N(rng), N(rng));
    u.normalize();
    if (u.z() < -0.2) continue;
    p.row(k++) = (c + R * u + 0.5 * Eigen::Vector3d(N(rng), N(rng), N(rng))).transpose();
  }
  const SphereFit f = fit_sphere(p);
  EXPECT_LT((f.centre - c).norm(), 0.1);
  EXPECT_NEAR(f.radius, R, 0.1);
  EXPECT_NEAR(f.rms_mm, 0.5, 0.05);  // the noise, 0.5 mm per axis, is 0.5 mm along the normal
  PointMatrix flat(10, 3);
  for (int i = 0; i < 10; ++i) flat.row(i) << i, i * i % 7, 0;
  EXPECT_THROW(fit_sphere(flat), cm::InputError);
  EXPECT_THROW(fit_sphere(p.topRows(3)), cm::InputError);
}

}  // namespace
