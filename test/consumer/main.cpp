// Uses the installed corticomap: (1) the B field of a single circular loop on its axis against the
// closed form mu0 I R^2 / (2 (R^2 + z^2)^(3/2)); (2) E of a shipped coil (the data directory of
// the install: corticomap_DATA_DIR, core/data_dir.h) at given points, printed for comparison with the installed CLI.
//   consumer X,Y,Z [X,Y,Z ...]   prints "ring_B_max_rel_error <e>" and one "E <x> <y> <z>" line
//                                per point (MagStim-70, coil frame, dI/dt 1e6 A/s, V/m)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "coil/load_coil.h"
#include "core/data_dir.h"
#include "field/coil_field.h"

int main(int argc, char** argv) {
  namespace f = cm::field;
  f::FieldRequest b_request;
  b_request.quantity = f::Quantity::B;
  b_request.current = 1000.0;  // A
  b_request.device = f::Device::Cpu;

  const double radius = 30.0;  // mm
  cm::coil::Coil ring;
  ring.rings.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1), radius, 1.0});
  cm::PointMatrix axis(5, 3);
  for (int i = 0; i < 5; ++i) axis.row(i) << 0.0, 0.0, 5.0 + 10.0 * i;
  const cm::PointMatrix b = f::coil_field(ring, axis, Eigen::Matrix4d::Identity(), b_request);
  double worst = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double r = radius * 1e-3, z = axis(i, 2) * 1e-3, mu0 = 4e-7 * M_PI;
    const double exact = mu0 * b_request.current * r * r / (2.0 * std::pow(r * r + z * z, 1.5));
    worst = std::max(worst, std::abs(b(i, 2) - exact) / exact);
    worst = std::max(worst, std::hypot(b(i, 0), b(i, 1)) / exact);
  }
  std::printf("ring_B_max_rel_error %.3e\n", worst);

  cm::set_data_directory(CONSUMER_DATA_DIR);  // corticomap_DATA_DIR of the package config
  const cm::coil::Coil coil = cm::coil::load_coil(cm::data_path("coils/MagStim-70.json"));
  cm::PointMatrix points(argc - 1, 3);
  for (int i = 1; i < argc; ++i)
    if (std::sscanf(argv[i], "%lf,%lf,%lf", &points(i - 1, 0), &points(i - 1, 1), &points(i - 1, 2)) != 3) {
      std::fprintf(stderr, "consumer: expected X,Y,Z, got '%s'\n", argv[i]);
      return 2;
    }
  f::FieldRequest e_request;
  e_request.device = f::Device::Cpu;
  const cm::PointMatrix e = f::coil_field(coil, points, Eigen::Matrix4d::Identity(), e_request);
  for (int i = 0; i < e.rows(); ++i) std::printf("E %.9g %.9g %.9g\n", e(i, 0), e(i, 1), e(i, 2));
  return worst < 1e-9 ? 0 : 1;
}
