// The mapping engine: field matrix entries vs the field module, OpenCL vs CPU maps, grid vs
// exact maps, chunking invariance, hotspot regions, constant responses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/input_error.h"

#include "field/coil_field.h"
#include "mapping/hotspot.h"
#include "mapping/motor_map.h"
#include "mapping/simulate_mapping.h"
#include "mapping_fixtures.h"
#include "opencl/opencl_runtime.h"

using namespace cm;
using namespace cm::mapping;

namespace {

struct Session {
  TriangleMesh cortex, scalp;
  coil::Coil coil;
  StimulationRecords records;
  int hotspot = 0;
};

// The cortex cap: icosphere vertices with z > 30 mm (the "top of the head").
Session make_session(int n_pulses, std::uint64_t seed) {
  Session s;
  TriangleMesh sphere = test_mapping::icosphere(70, 4);
  s.scalp = test_mapping::icosphere(85, 3);
  s.cortex = sphere;
  s.coil = test_mapping::figure8_rings();
  s.hotspot = nearest_vertex(s.cortex, Eigen::Vector3d(-20, 10, 66));
  MappingSimulation sim;
  sim.hotspot_vertex = s.hotspot;
  sim.n_pulses = n_pulses;
  sim.seed = seed;
  s.records = simulate_mapping(s.cortex, s.scalp, s.coil, sim);
  return s;
}

FieldMatrixInput session_input(const Session& s) {
  FieldMatrixInput in;
  in.coil = &s.coil;
  in.poses = s.records.poses;
  in.didt = s.records.didt;
  return in;
}

MapOptions options(field::Device d, FieldMode f, std::vector<stats::Statistic> st = {stats::Statistic::Kendall}) {
  MapOptions o;
  o.device = d;
  o.field = f;
  o.statistics = st;
  return o;
}

}  // namespace

// Air, and the sphere model with local fits to the scalp (an icosphere about 0, so every fitted
// centre is ~0 and the cortex sphere is concentric: the sphere's E is tangential to it, E.n ~ 0 up
// to the faceting of the mesh normals).
TEST(FieldMatrix, EntriesEqualTheFieldModule) {
  Session s = make_session(6, 2);
  FieldMatrixInput in = session_input(s);
  field::HeadModel sphere;
  sphere.kind = field::HeadModelKind::Sphere;
  sphere.scalp = std::make_shared<const PointMatrix>(s.scalp.vertices);
  const std::vector<field::Sphere> spheres = field::pose_spheres(sphere, s.records.poses);
  for (const auto& sp : spheres) {
    EXPECT_LT(sp.centre.norm(), 1.0);
    EXPECT_NEAR(sp.radius, 85, 1.0);
  }
  const int V = 50;
  for (bool with_sphere : {false, true})
    for (FieldQuantity q : {FieldQuantity::Magnitude, FieldQuantity::Normal, FieldQuantity::Tangential}) {
      in.quantity = q;
      in.spheres = with_sphere ? spheres : std::vector<field::Sphere>{};
      std::vector<double> X(V * in.poses.size());
      field_matrix_cpu(in, s.cortex.vertices.topRows(V), s.cortex.normals.topRows(V), X.data());
      for (size_t i = 0; i < in.poses.size(); ++i) {
        field::FieldRequest r;
        r.didt = in.didt[i];
        r.device = field::Device::Cpu;
        if (with_sphere) {
          r.head_model.kind = field::HeadModelKind::Sphere;
          r.head_model.sphere = spheres[i];
        }
        PointMatrix E = field::coil_field_cpu(s.coil, s.cortex.vertices.topRows(V), in.poses[i], r);
        for (int v = 0; v < V; ++v) {
          Eigen::Vector3d e = E.row(v), n = s.cortex.normals.row(v);
          double expected = q == FieldQuantity::Magnitude ? e.norm()
                            : q == FieldQuantity::Normal  ? e.dot(n)
                                                          : (e - e.dot(n) * n).norm();
          EXPECT_NEAR(X[i * V + v], expected, 1e-12 * e.norm());
          if (with_sphere && q == FieldQuantity::Normal) {
            EXPECT_LT(std::abs(X[i * V + v]), 0.05 * e.norm());
          }
        }
      }
    }
}

// The rings' multipole far field (kernels/ring_multipole.h) against every ring's closed form, in double.
TEST(FieldMatrix, FarFieldMultipoleEqualsDirectRings) {
  Session s = make_session(8, 9);
  FieldMatrixInput in = session_input(s);
  const long V = s.cortex.vertices.rows();
  std::vector<double> multipole(V * in.poses.size()), direct(multipole.size());
  field_matrix_cpu(in, s.cortex.vertices, s.cortex.normals, multipole.data());
  in.far_field = FarField::Direct;
  field_matrix_cpu(in, s.cortex.vertices, s.cortex.normals, direct.data());
  double worst = 0;
  for (size_t k = 0; k < direct.size(); ++k) worst = std::max(worst, std::abs(multipole[k] - direct[k]) / direct[k]);
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(worst, 0.0);  // the multipole path was taken (identical sums would mean it was not)
}

// OpenCL computes each chunk in a spatial order (core/spatial_order.h) and returns everything in the
// caller's: its field summary matches the CPU's vertex by vertex, for the exact field (multipole and
// direct rings on OpenCL against direct rings on the CPU) and for the grid; the cortex scaled 3x puts
// many vertices outside the grid's box (|x|, |y| <= 150 mm, z >= 0 in the coil frames), which then
// take the exact field (field_matrix_fixup).
TEST(MotorMap, OpenClFieldIsReturnedInVertexOrder) {
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Session s = make_session(20, 10);
  TriangleMesh large = s.cortex;
  large.vertices *= 3.0;
  for (const TriangleMesh* cortex : {&s.cortex, &large})
    for (FieldMode mode : {FieldMode::Exact, FieldMode::Grid})
      for (FarField far : {FarField::Multipole, FarField::Direct}) {
        if (cortex == &large && mode == FieldMode::Exact) continue;
        MapOptions o = options(field::Device::Cpu, mode);
        o.field_summary = true;
        o.far_field = FarField::Direct;
        MotorMap cpu = compute_motor_map(*cortex, s.records, s.coil, o);
        o.device = field::Device::OpenCL;
        o.far_field = far;
        MotorMap gpu = compute_motor_map(*cortex, s.records, s.coil, o);
        ASSERT_EQ(gpu.field_max.size(), cpu.field_max.size());
        double worst = 0;
        for (size_t v = 0; v < cpu.field_max.size(); ++v) {
          worst = std::max(worst, std::abs(gpu.field_max[v] - cpu.field_max[v]) / cpu.field_max[v]);
          worst = std::max(worst, std::abs(gpu.field_mean[v] - cpu.field_mean[v]) / cpu.field_mean[v]);
        }
        // Float against double, measured: exact multipole 4.1e-6, exact direct 3.6e-5 (the float closed
        // forms' AGM branch loses more than the multipole sum), grid 3.2e-5 (the cell position in float).
        EXPECT_LE(worst, mode == FieldMode::Exact && far == FarField::Multipole ? 1e-5 : 1e-4)
            << field_mode_name(mode) << " " << far_field_name(far) << (cortex == &large ? " large" : "");
      }
}

// A chunk of 40,962 vertices: the OpenCL source's host loops (Z-order, gathering the vertices,
// scattering the maps back) run in two halves (core/split_in_two.h, from 2^15 vertices on). The field
// comes back in vertex order (against the CPU, as above), and the fused tau map equals the one from
// the kept field matrix.
TEST(MotorMap, OpenClMapsOfChunksSplitInTwoAreInVertexOrder) {
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Session s = make_session(20, 12);
  TriangleMesh cortex = test_mapping::icosphere(70, 6);
  ASSERT_GE(cortex.vertices.rows(), 1 << 15);
  MapOptions o = options(field::Device::Cpu, FieldMode::Grid);
  o.field_summary = true;
  const MotorMap cpu = compute_motor_map(cortex, s.records, s.coil, o);
  o.device = field::Device::OpenCL;
  const MotorMap kept = compute_motor_map(cortex, s.records, s.coil, o);
  double worst = 0;
  for (size_t v = 0; v < cpu.field_max.size(); ++v) {
    worst = std::max(worst, std::abs(kept.field_max[v] - cpu.field_max[v]) / cpu.field_max[v]);
    worst = std::max(worst, std::abs(kept.field_mean[v] - cpu.field_mean[v]) / cpu.field_mean[v]);
  }
  EXPECT_LE(worst, 1e-4);
  o.field_summary = false;
  const MotorMap fused = compute_motor_map(cortex, s.records, s.coil, o);
  size_t differ = 0, nonzero = 0;
  for (size_t v = 0; v < kept.layers[0].values.size(); ++v) {
    differ += fused.layers[0].values[v] != kept.layers[0].values[v];
    nonzero += kept.layers[0].values[v] != 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(nonzero, kept.layers[0].values.size() / 2);
}

// One muscle and tau on the OpenCL grid path map straight from the field (kernels/grid_kendall_map.cl,
// the field matrix in private memory only); the field summary makes the engine keep the field matrix
// instead (field_matrix_grid + stats_kendall_pairs). Both give the same map, for amplitudes and for
// threshold responses (|tau|), and on the cortex scaled 3x, whose vertices outside the grid take the
// fused path's fallback (those vertices mapped again with the exact field).
TEST(MotorMap, FusedGridTauEqualsTheFieldMatrixPath) {
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Session s = make_session(34, 11);
  TriangleMesh large = s.cortex;
  large.vertices *= 3.0;
  // The large cortex has vertices outside the grid's box (|x|, |y| <= 150 mm, z >= 0, mapping_grid_spec).
  int outside = 0;
  for (Eigen::Index v = 0; v < large.vertices.rows(); ++v) {
    bool out = false;
    for (const auto& T : s.records.poses) {
      const Eigen::Vector3d q =
          T.topLeftCorner<3, 3>().transpose() * (large.vertices.row(v).transpose() - T.topRightCorner<3, 1>());
      out |= std::abs(q.x()) > 160 || std::abs(q.y()) > 160 || q.z() < -5;
    }
    outside += out;
  }
  EXPECT_GT(outside, 0);
  for (const TriangleMesh* cortex : {&s.cortex, &large})
    for (stats::ResponseKind kind : {stats::ResponseKind::Amplitude, stats::ResponseKind::Threshold}) {
      MapOptions o = options(field::Device::OpenCL, FieldMode::Grid);
      o.kind = kind;
      const MotorMap fused = compute_motor_map(*cortex, s.records, s.coil, o);
      o.field_summary = true;
      const MotorMap kept = compute_motor_map(*cortex, s.records, s.coil, o);
      ASSERT_EQ(fused.layers[0].values.size(), kept.layers[0].values.size());
      size_t nonzero = 0;
      for (size_t v = 0; v < kept.layers[0].values.size(); ++v) {
        EXPECT_EQ(fused.layers[0].values[v], kept.layers[0].values[v]) << "vertex " << v;
        nonzero += kept.layers[0].values[v] != 0;
      }
      EXPECT_GT(nonzero, kept.layers[0].values.size() / 2);
    }
}

TEST(MotorMap, PlantedHotspotIsFoundOnTheSphere) {
  Session s = make_session(40, 3);
  MotorMap m = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::Cpu, FieldMode::Exact));
  Hotspot h = find_hotspot(m.layers[0].values, s.cortex, true);
  EXPECT_LE((s.cortex.vertices.row(h.vertex) - s.cortex.vertices.row(s.hotspot)).norm(), 5.0);
}

TEST(MotorMap, OpenClAgreesWithCpuAwayFromTies) {
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Session s = make_session(34, 4);
  for (FieldMode mode : {FieldMode::Exact, FieldMode::Grid}) {
    MotorMap cpu = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::Cpu, mode));
    MotorMap gpu = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::OpenCL, mode));
    EXPECT_EQ(find_hotspot(cpu.layers[0].values, s.cortex, true).vertex,
              find_hotspot(gpu.layers[0].values, s.cortex, true).vertex);
    // Near-ties: two pulses whose field at a vertex differs by less than float precision can
    // swap order in float; such vertices are excluded (counted, and they must be rare).
    FieldMatrixInput in = session_input(s);
    const long V = s.cortex.vertices.rows();
    const int n = static_cast<int>(in.poses.size());
    std::vector<double> X(V * n);
    field_matrix_cpu(in, s.cortex.vertices, s.cortex.normals, X.data());
    int excluded = 0;
    double worst = 0;
    for (long v = 0; v < V; ++v) {
      std::vector<double> x(n);
      for (int i = 0; i < n; ++i) x[i] = X[i * V + v];
      std::sort(x.begin(), x.end());
      bool near_tie = false;
      // float field error ~1e-6 relative (exact), trilinear ~1e-3 (grid)
      const double tie = mode == FieldMode::Exact ? 1e-5 : 2e-3;
      for (int i = 1; i < n; ++i) near_tie |= (x[i] - x[i - 1]) <= tie * x[i];
      if (near_tie) {
        ++excluded;
        continue;
      }
      if (mode == FieldMode::Exact)
        worst = std::max(worst, std::abs(cpu.layers[0].values[v] - gpu.layers[0].values[v]));
    }
    if (mode == FieldMode::Exact) {
      EXPECT_LE(worst, 1e-5);
    }
    if (mode == FieldMode::Exact) {
      EXPECT_LT(excluded, V / 10);  // ties are rare
    }
  }
}

TEST(MotorMap, GridAndExactMapsAgree) {
  Session s = make_session(40, 5);
  MotorMap exact = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::Cpu, FieldMode::Exact));
  MotorMap grid = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::Cpu, FieldMode::Grid));
  EXPECT_EQ(find_hotspot(exact.layers[0].values, s.cortex, true).vertex,
            find_hotspot(grid.layers[0].values, s.cortex, true).vertex);
  double worst = 0, sum = 0;
  for (size_t v = 0; v < exact.layers[0].values.size(); ++v) {
    double d = std::abs(exact.layers[0].values[v] - grid.layers[0].values[v]);
    worst = std::max(worst, d);
    sum += d;
  }
  // tau moves in steps of 2/(n(n-1)) = 1.3e-3: a few swapped pairs at most, on average far less.
  EXPECT_LE(worst, 0.02);
  EXPECT_LE(sum / exact.layers[0].values.size(), 1e-3);
}

TEST(MotorMap, ChunkingDoesNotChangeTheResult) {
  Session s = make_session(12, 6);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact, stats::all_statistics());
  MotorMap whole = compute_motor_map(s.cortex, s.records, s.coil, o);
  o.max_chunk_entries = 12 * 37;  // 37 vertices per chunk
  MotorMap chunked = compute_motor_map(s.cortex, s.records, s.coil, o);
  for (size_t k = 0; k < whole.layers.size(); ++k) EXPECT_EQ(whole.layers[k].values, chunked.layers[k].values);
}

TEST(MotorMap, ConstantResponsesGiveZerosAndAWarning) {
  Session s = make_session(10, 7);
  s.records.responses.setConstant(1.5);
  MotorMap m = compute_motor_map(s.cortex, s.records, s.coil, options(field::Device::Auto, FieldMode::Grid));
  ASSERT_EQ(m.warnings.size(), 1u);
  for (double v : m.layers[0].values) EXPECT_EQ(v, 0.0);
}

TEST(Hotspot, CountsSeparateRegionsWithinFivePercent) {
  // A strip of 10 x 2 vertices (two triangles per cell); peaks at columns 1 and 7.
  TriangleMesh m;
  m.vertices.resize(20, 3);
  for (int i = 0; i < 10; ++i) {
    m.vertices.row(i) << i, 0, 0;
    m.vertices.row(10 + i) << i, 1, 0;
  }
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i < 9; ++i) {
    f.push_back({i, i + 1, 10 + i});
    f.push_back({i + 1, 11 + i, 10 + i});
  }
  m.faces.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) m.faces.row(i) = f[i].transpose();
  std::vector<double> values(20, 0.1);
  values[1] = 1.0;
  values[11] = 0.97;  // same region as vertex 1 (joined by an edge)
  values[7] = 0.96;   // a second region
  values[4] = 0.94;   // below 95 %
  Hotspot h = find_hotspot(values, m, true);
  EXPECT_EQ(h.vertex, 1);
  EXPECT_EQ(h.n_max_regions, 2);
  values[7] = 0.9;
  EXPECT_EQ(find_hotspot(values, m, true).n_max_regions, 1);
  // Minimum-type maps (CoG): the best value is the smallest.
  std::vector<double> dist(20, 1.0);
  dist[5] = 0.0;
  dist[15] = 0.03;
  Hotspot c = find_hotspot(dist, m, false);
  EXPECT_EQ(c.vertex, 5);
  EXPECT_EQ(c.n_max_regions, 1);
}

// --- Permutations, bootstrap, metrics (map_uncertainty.h, map_metrics.h) ---

namespace {

StimulationRecords reordered(const StimulationRecords& r, const std::vector<int>& idx, bool responses_only) {
  StimulationRecords o = r;
  for (size_t k = 0; k < idx.size(); ++k) {
    o.responses.row(k) = r.responses.row(idx[k]);
    if (!responses_only) {
      o.poses[k] = r.poses[idx[k]];
      o.didt[k] = r.didt[idx[k]];
    }
  }
  return o;
}

}  // namespace

TEST(MapUncertainty, PermutationNullMaximaAndPValuesEqualABruteForce) {
  Session s = make_session(12, 8);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact, {stats::Statistic::Kendall, stats::Statistic::Pearson});
  o.permutations = 25;
  o.seed = 4;
  MotorMap m = compute_motor_map(s.cortex, s.records, s.coil, o);
  const auto perms = permutation_samples(12, 25, 4);
  for (size_t l = 0; l < m.layers.size(); ++l) {
    std::vector<double> maxima;
    for (const auto& p : perms) {
      MotorMap pm = compute_motor_map(s.cortex, reordered(s.records, p, true), s.coil,
                                      options(field::Device::Cpu, FieldMode::Exact, {m.layers[l].statistic}));
      maxima.push_back(*std::max_element(pm.layers[0].values.begin(), pm.layers[0].values.end()));
    }
    std::sort(maxima.begin(), maxima.end());
    EXPECT_EQ(m.layers[l].null_maxima, maxima);
    for (size_t v = 0; v < m.layers[l].values.size(); ++v) {
      const double at_least =
          std::count_if(maxima.begin(), maxima.end(), [&](double x) { return x >= m.layers[l].values[v]; });
      ASSERT_DOUBLE_EQ(m.layers[l].p_fwe[v], (1 + at_least) / 26.0);
    }
  }
  // Chunks keep running maxima: the same null distribution.
  o.max_chunk_entries = 12 * 37;
  MotorMap chunked = compute_motor_map(s.cortex, s.records, s.coil, o);
  EXPECT_EQ(chunked.layers[0].null_maxima, m.layers[0].null_maxima);
  EXPECT_EQ(permutation_samples(12, 25, 4), perms);
  EXPECT_NE(permutation_samples(12, 25, 5), perms);
}

TEST(MapUncertainty, BootstrapHotspotsAreTheHotspotsOfResampledSessions) {
  Session s = make_session(14, 9);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact);
  o.bootstrap = 12;
  o.seed = 2;
  o.max_chunk_entries = 14 * 50;
  MotorMap m = compute_motor_map(s.cortex, s.records, s.coil, o);
  const auto boots = bootstrap_samples(14, 12, 2);
  ASSERT_EQ(m.layers[0].bootstrap_hotspots.size(), 12u);
  for (size_t b = 0; b < boots.size(); ++b) {
    for (int i : boots[b]) ASSERT_TRUE(i >= 0 && i < 14);
    MotorMap bm = compute_motor_map(s.cortex, reordered(s.records, boots[b], false), s.coil,
                                    options(field::Device::Cpu, FieldMode::Exact));
    EXPECT_EQ(m.layers[0].bootstrap_hotspots[b], find_hotspot(bm.layers[0].values, s.cortex, true).vertex) << b;
  }
  const HotspotRegion& r = m.layers[0].region;
  EXPECT_EQ(r.n_bootstrap, 12);
  // The region holds at least 0.95 * 12 of the 12 replicates, so all of them here: its radius is the
  // largest distance of a replicate hotspot from the hotspot.
  const int h = find_hotspot(m.layers[0].values, s.cortex, true).vertex;
  std::vector<double> d;
  for (int v : m.layers[0].bootstrap_hotspots)
    d.push_back((s.cortex.vertices.row(v) - s.cortex.vertices.row(h)).norm());
  EXPECT_DOUBLE_EQ(r.radius_mm, *std::max_element(d.begin(), d.end()));
  EXPECT_EQ(r.mask[h], 1.0);
}

TEST(MapUncertainty, OpenClResamplingAgreesWithCpu) {
  if (!opencl::available()) GTEST_SKIP() << "no OpenCL platform";
  Session s = make_session(20, 10);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact, {stats::Statistic::Pearson});
  o.permutations = 20;
  o.bootstrap = 8;
  MotorMap c = compute_motor_map(s.cortex, s.records, s.coil, o);
  o.device = field::Device::OpenCL;
  MotorMap g = compute_motor_map(s.cortex, s.records, s.coil, o);
  // Float field and float sums: rho within 1e-4 (measured 1.6e-5).
  ASSERT_EQ(g.layers[0].null_maxima.size(), 20u);
  for (size_t k = 0; k < c.layers[0].null_maxima.size(); ++k)
    EXPECT_NEAR(g.layers[0].null_maxima[k], c.layers[0].null_maxima[k], 1e-4);
  EXPECT_EQ(g.layers[0].bootstrap_hotspots, c.layers[0].bootstrap_hotspots);
  // Kendall: the OpenCL source's batched permutation kernel against the CPU's map per permutation
  // (tau counts are exact in float; threshold kind maps |tau|).
  for (stats::ResponseKind kind : {stats::ResponseKind::Amplitude, stats::ResponseKind::Threshold}) {
    MapOptions k = options(field::Device::Cpu, FieldMode::Exact, {stats::Statistic::Kendall});
    k.kind = kind;
    k.permutations = 30;
    k.max_chunk_entries = 20 * 37;  // several chunks, the last one partial
    MotorMap kc = compute_motor_map(s.cortex, s.records, s.coil, k);
    k.device = field::Device::OpenCL;
    MotorMap kg = compute_motor_map(s.cortex, s.records, s.coil, k);
    ASSERT_EQ(kg.layers[0].null_maxima.size(), 30u);
    for (size_t q = 0; q < 30; ++q) EXPECT_NEAR(kg.layers[0].null_maxima[q], kc.layers[0].null_maxima[q], 1e-6) << q;
  }
}

TEST(MapUncertainty, RegionAndMetricsOnAHandMadeMap) {
  // Two triangles in the plane z = 0: (0,0) (1,0) (0,1) (1,1); areas 0.5 each.
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 1, 3, 2;
  const std::vector<double> area = vertex_areas(mesh);
  EXPECT_NEAR(area[0], 0.5 / 3, 1e-15);
  EXPECT_NEAR(area[1], 1.0 / 3, 1e-15);
  const std::vector<double> values{1.0, 0.6, 0.2, 0.8};
  MapMetrics mm = map_metrics(values, mesh, true, 0, 0.5);
  // S = {0, 1, 3}: area 1/6 + 1/3 + 1/6; volume sum a g.
  EXPECT_NEAR(mm.area_mm2, 2.0 / 3, 1e-15);
  EXPECT_NEAR(mm.volume, 1.0 / 6 + 0.6 / 3 + 0.8 / 6, 1e-15);
  const double w = 1.0 / 6 + 0.6 / 3 + 0.8 / 6;
  EXPECT_NEAR(mm.cog_mm.x(), (0.6 / 3 + 0.8 / 6) / w, 1e-15);
  EXPECT_NEAR(mm.cog_mm.y(), (0.8 / 6) / w, 1e-15);
  EXPECT_EQ(mm.n_regions, 1);  // 0-1 and 1-3 are edges
  EXPECT_NEAR(mm.hotspot_to_cog_mm, mm.cog_mm.norm(), 1e-15);
  EXPECT_EQ(map_metrics(std::vector<double>(4, 0.0), mesh, true, 0).area_mm2, 0.0);
  // CoG maps: goodness 1 - value.
  EXPECT_NEAR(map_metrics({0.0, 0.4, 0.8, 0.2}, mesh, false, 0, 0.5).area_mm2, 2.0 / 3, 1e-15);

  // Replicate hotspots: vertex 0 x7, 1 x2, 3 x1. 80 %: 0 holds 7 of the 8 needed, 0 and 1 hold 9.
  HotspotRegion r = hotspot_region(mesh, 0, {0, 0, 1, 3, 0, 1, 0, 0, 0, 0}, 0.8);
  EXPECT_EQ(r.mask, (std::vector<double>{1, 1, 0, 0}));
  EXPECT_DOUBLE_EQ(r.radius_mm, 1.0);
  EXPECT_NEAR(r.area_mm2, 0.5 / 3 + 1.0 / 3, 1e-15);
  EXPECT_NEAR(r.extent_mm, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.hotspot_frequency, 0.7);
  EXPECT_EQ(r.n_distinct_hotspots, 3);
  // 70 %: vertex 0 alone; 95 %: all three (9 of 10 are not enough).
  EXPECT_EQ(hotspot_region(mesh, 0, {0, 0, 1, 3, 0, 1, 0, 0, 0, 0}, 0.7).mask, (std::vector<double>{1, 0, 0, 0}));
  r = hotspot_region(mesh, 0, {0, 0, 1, 3, 0, 1, 0, 0, 0, 0}, 0.95);
  EXPECT_EQ(r.mask, (std::vector<double>{1, 1, 0, 1}));
  EXPECT_NEAR(r.radius_mm, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.extent_mm, std::sqrt(2.0), 1e-15);

  EXPECT_DOUBLE_EQ(fwe_threshold({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19}, 0.05), 19);
  const std::vector<double> p = fwe_p_values({0.5, 2, 20}, {1, 2, 3});
  EXPECT_EQ(p, (std::vector<double>{1.0, 0.75, 0.25}));
}

// The joining functions check their inputs themselves (Python's mapping.fwe_* / hotspot_region call them directly).
TEST(MapUncertainty, JoiningFunctionsRefuseBadInput) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  mesh.faces.resize(1, 3);
  mesh.faces << 0, 1, 2;
  EXPECT_THROW(fwe_p_values({0.5}, {}), InputError);
  EXPECT_THROW(fwe_p_values({0.5}, {2, 1}), InputError);
  EXPECT_THROW(fwe_threshold({}, 0.05), InputError);
  EXPECT_THROW(fwe_threshold({1, 2}, 0.0), InputError);
  EXPECT_THROW(fwe_threshold({1, 2}, 1.0), InputError);
  EXPECT_THROW(fwe_threshold({1, 2}, std::nan("")), InputError);
  EXPECT_DOUBLE_EQ(fwe_threshold({1, 2}, 0.5), 2);
  EXPECT_THROW(hotspot_region(mesh, 3, {0}, 0.95), InputError);
  EXPECT_THROW(hotspot_region(mesh, -1, {0}, 0.95), InputError);
  EXPECT_THROW(hotspot_region(mesh, 0, {}, 0.95), InputError);
  EXPECT_THROW(hotspot_region(mesh, 0, {0, 3}, 0.95), InputError);
  EXPECT_THROW(hotspot_region(mesh, 0, {0, -2}, 0.95), InputError);
  EXPECT_THROW(hotspot_region(mesh, 0, {0}, 1.0), InputError);
  EXPECT_THROW(hotspot_region(mesh, 0, {0}, 0.0), InputError);
  EXPECT_EQ(hotspot_region(mesh, 0, {0, 0, 2}, 0.5).mask, (std::vector<double>{1, 0, 0}));
}

TEST(MapUncertainty, BadCountsAreInputErrors) {
  Session s = make_session(10, 11);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact);
  o.permutations = -1;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
  o.permutations = kMaxResamples + 1;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
  o.permutations = 0;
  o.bootstrap = -3;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
  o.bootstrap = 0;
  o.confidence = 1.0;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
  o.confidence = 0.95;
  o.statistics = {stats::Statistic::R2Sigmoid};  // 10 pulses >= 8: a sigmoid4 fit is allowed
  EXPECT_NO_THROW(compute_motor_map(s.cortex, s.records, s.coil, o));
  o.kind = stats::ResponseKind::Threshold;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
}

// The sphere model in the mapping engine: OpenCL agrees with the CPU, the grid path is refused.
TEST(MotorMap, SphereHeadModelInTheExactPath) {
  Session s = make_session(8, 6);
  MapOptions o = options(field::Device::Cpu, FieldMode::Exact);
  o.head_model.kind = field::HeadModelKind::Sphere;
  o.head_model.scalp = std::make_shared<const PointMatrix>(s.scalp.vertices);
  MotorMap cpu = compute_motor_map(s.cortex, s.records, s.coil, o);
  if (opencl::available()) {
    o.device = field::Device::OpenCL;
    MotorMap gpu = compute_motor_map(s.cortex, s.records, s.coil, o);
    EXPECT_EQ(find_hotspot(cpu.layers[0].values, s.cortex, true).vertex,
              find_hotspot(gpu.layers[0].values, s.cortex, true).vertex);
  }
  o.field = FieldMode::Grid;
  EXPECT_THROW(compute_motor_map(s.cortex, s.records, s.coil, o), InputError);
}
