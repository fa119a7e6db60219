#include "bench/field_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <tuple>

#include "bench/cost_model.h"
#include "bench/machine_limits.h"
#include "core/input_error.h"
#include "field/coil_field.h"
#include "field/sampled_grid.h"
#include "opencl/opencl_runtime.h"

namespace cm::bench {

using namespace field;

// Figure-of-eight of 2 wings x 9 turns x 128 straight segments (2304 segments).
coil::Coil segment_benchmark_coil() {
  coil::Coil c;
  for (int wing = 0; wing < 2; ++wing)
    for (int t = 0; t < 9; ++t) {
      double r = 26 + 2.25 * t, cx = wing ? 45 : -45, sense = wing ? 1 : -1;
      for (int i = 0; i < 128; ++i) {
        double a0 = 2 * M_PI * i / 128, a1 = 2 * M_PI * (i + 1) / 128;
        c.segments.push_back({{cx + r * std::cos(a0), sense * r * std::sin(a0), 0},
                              {cx + r * std::cos(a1), sense * r * std::sin(a1), 0},
                              1.0});
      }
    }
  return c;
}

// 10 layers of the MagStim-70 rings (2 x 9 per layer: 180 rings).
coil::Coil ring_benchmark_coil() {
  coil::Coil c;
  for (int layer = 0; layer < 10; ++layer)
    for (int wing = 0; wing < 2; ++wing)
      for (int t = 0; t < 9; ++t)
        c.rings.push_back({{wing ? 45.0 : -45.0, 0, -0.5 * layer}, {0, 0, 1}, 26 + 2.25 * t, wing ? 1.0 : -1.0});
  return c;
}

// 2712 dipoles, the size of SimNIBS' Magstim_70mm_Fig8.ccd.
coil::Coil dipole_benchmark_coil() {
  coil::Coil c;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-80, 80);
  for (int i = 0; i < 2712; ++i) c.dipoles.push_back({{U(rng), U(rng) * 0.6, -4.0 - i % 3}, {0, 0, 2.8e-5}});
  return c;
}

PointMatrix benchmark_points(int n) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> U(-60, 60), Z(10, 60);
  PointMatrix p(n, 3);
  for (int i = 0; i < n; ++i) p.row(i) << U(rng), U(rng), Z(rng);
  return p;
}

namespace {

// The benchmark sphere (coil frame): centre 200 mm deep, radius 195 mm, so the dipoles (z <= -4)
// lie outside it; the benchmark points pulled radially inside it (at least 5 mm deep).
HeadModel benchmark_sphere() {
  HeadModel m;
  m.kind = HeadModelKind::Sphere;
  m.sphere.centre = Eigen::Vector3d(0, 0, 200);
  m.sphere.radius = 195;
  return m;
}

PointMatrix inside_benchmark_sphere(const PointMatrix& p) {
  const Sphere s = benchmark_sphere().sphere;
  PointMatrix q = p;
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const Eigen::RowVector3d d = q.row(i) - s.centre.transpose();
    q.row(i) = s.centre.transpose() + d * std::min(1.0, (s.radius - 5) / d.norm());
  }
  return q;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Calls per second of `call`, repeated for at least min_seconds after one warm-up call: the mean
// over the calls and, if `best` is given, that of the fastest call.
double calls_per_second(const std::function<void()>& call, double min_seconds, double* best = nullptr) {
  call();
  auto start = std::chrono::steady_clock::now();
  int calls = 0;
  double elapsed = 0, fastest = 1e300;
  do {
    const auto t0 = std::chrono::steady_clock::now();
    call();
    ++calls;
    const auto t1 = std::chrono::steady_clock::now();
    fastest = std::min(fastest, std::chrono::duration<double>(t1 - t0).count());
    elapsed = std::chrono::duration<double>(t1 - start).count();
  } while (elapsed < min_seconds);
  if (best) *best = 1.0 / fastest;
  return calls / elapsed;
}

}  // namespace

std::map<std::string, double> run_field_benchmark(const FieldBenchmarkOptions& o) {
  if (o.points < 1)
    throw InputError("bench field: points (--points) must be positive, got " + std::to_string(o.points));
  if (!(o.min_seconds > 0) || !std::isfinite(o.min_seconds))
    throw InputError("bench field: seconds (--seconds) must be a positive time, got " + std::to_string(o.min_seconds));
  std::map<std::string, double> r;
  const coil::Coil seg = segment_benchmark_coil(), ring = ring_benchmark_coil(), dip = dipole_benchmark_coil();
  const PointMatrix pts = benchmark_points(o.points);
  // The CPU reference is ~100x slower: a tenth of the points keeps the run short.
  const PointMatrix cpu_pts = pts.topRows(std::max(1, o.points / 10));
  r["n_segments"] = seg.segments.size();
  r["n_rings"] = ring.rings.size();
  r["n_dipoles"] = dip.dipoles.size();
  r["n_points"] = o.points;
  GridSpec spec;  // the default mapping grid, 1.5 mm
  // The device's limits are measured before and after the paths and the better of each kept, so that
  // a load that changes during the run lowers the fractions of the bound rather than raising them.
  const bool with_limits = o.opencl && opencl::available();
  MachineLimits limits;
  if (with_limits) limits = measure_machine_limits();
  std::vector<std::pair<std::string, Device>> devices;
  if (o.opencl && opencl::available()) devices.push_back({"opencl", Device::OpenCL});
  if (o.cpu) devices.push_back({"cpu", Device::Cpu});
  FieldRequest req;
  for (auto& [name, device] : devices) {
    req.device = device;
    const PointMatrix& p = device == Device::Cpu ? cpu_pts : pts;
    const double n = static_cast<double>(p.rows());
    const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
    auto run = [&](const coil::Coil& c) { return [&, cptr = &c] { coil_field(*cptr, p, I, req); }; };
    for (const auto& [path, coil, elements] :
         {std::tuple{"segment", &seg, seg.segments.size()}, std::tuple{"ring", &ring, ring.rings.size()},
          std::tuple{"dipole", &dip, dip.dipoles.size()}}) {
      double best = 0;
      r[std::string(path) + "_points_per_s_" + name] =
          n * elements * calls_per_second(run(*coil), o.min_seconds, &best);
      // The fastest call, as the machine limits are bests of launches: the fraction of the bound.
      if (device == Device::OpenCL) r[std::string(path) + "_points_per_s_opencl_best"] = n * elements * best;
    }
    {  // air and sphere on the same points, interleaved
      const PointMatrix sp = inside_benchmark_sphere(p);
      FieldRequest sreq = req;
      sreq.head_model = benchmark_sphere();
      std::vector<double> air, sphere;
      for (int rep = 0; rep < 5; ++rep) {
        air.push_back(calls_per_second([&] { coil_field(dip, sp, I, req); }, o.min_seconds / 5));
        sphere.push_back(calls_per_second([&] { coil_field(dip, sp, I, sreq); }, o.min_seconds / 5));
      }
      r["dipole_points_per_s_" + name + "_sphere"] = n * dip.dipoles.size() * median(sphere);
      r["dipole_sphere_cost_" + name] = median(air) / median(sphere);
    }
    // Grid sampling: the table is built once (by OpenCL when available), then sampled.
    SampledGrid grid = sample_coil_grid(ring, spec, Quantity::E, opencl::available() ? Device::OpenCL : Device::Cpu);
    // Real query sets (cortex vertices) are spatially coherent; random order would measure cache
    // misses in the 37 MB table instead of interpolation. Points sorted by 4 mm cell.
    PointMatrix gp = pts;
    std::vector<int> order(gp.rows());
    std::iota(order.begin(), order.end(), 0);
    auto cell = [&](int i) {
      Eigen::Vector3i c = (gp.row(i).transpose() / 4.0).array().floor().cast<int>();
      return std::make_tuple(c.z(), c.y(), c.x());
    };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cell(a) < cell(b); });
    for (size_t i = 0; i < order.size(); ++i) gp.row(i) = pts.row(order[i]);
    r["grid_points_per_s_" + name] =
        gp.rows() * calls_per_second([&] { grid_field(grid, ring, gp, I, req); }, o.min_seconds);
  }
  // The device's limits and each path's share of its bound (bench/cost_model.h).
  if (with_limits) add_cost_model_figures(r, best_of(limits, measure_machine_limits()));
  return r;
}

}  // namespace cm::bench
