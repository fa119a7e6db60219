#include "bench/map_benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <string>

#include "bench/stats_benchmark.h"
#include "coil/load_coil.h"
#include "io/read_mesh.h"
#include "mapping/motor_map.h"
#include "mapping/simulate_mapping.h"
#include "opencl/opencl_runtime.h"

namespace cm::bench {

using namespace mapping;
namespace {

// Resets the process's resident-memory high-water mark (VmHWM) to its current resident size, so that
// peak_rss_mb reads the peak of what follows (Linux: writing 5 to /proc/self/clear_refs). Where that is
// not possible, peak_rss_mb reads the peak of the whole process.
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5" << std::flush; }

// Peak resident memory in MB: VmHWM of /proc/self/status, else ru_maxrss (both kilobytes on Linux).
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The submesh of the `count` vertices nearest to p (faces whose three vertices are kept).
TriangleMesh nearest_region(const TriangleMesh& m, const Eigen::Vector3d& p, size_t count) {
  std::vector<int> idx(m.vertices.rows());
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> d(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) d[i] = (m.vertices.row(i).transpose() - p).squaredNorm();
  count = std::min(count, idx.size());
  std::nth_element(idx.begin(), idx.begin() + count, idx.end(), [&](int a, int b) { return d[a] < d[b]; });
  idx.resize(count);
  std::sort(idx.begin(), idx.end());
  std::vector<int> remap(m.vertices.rows(), -1);
  TriangleMesh r;
  r.vertices.resize(count, 3);
  r.normals.resize(count, 3);
  for (size_t i = 0; i < count; ++i) {
    remap[idx[i]] = static_cast<int>(i);
    r.vertices.row(i) = m.vertices.row(idx[i]);
    r.normals.row(i) = m.normals.row(idx[i]);
  }
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    Eigen::Vector3i t(remap[m.faces(f, 0)], remap[m.faces(f, 1)], remap[m.faces(f, 2)]);
    if (t.minCoeff() >= 0) faces.push_back(t);
  }
  r.faces.resize(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f) r.faces.row(f) = faces[f].transpose();
  return r;
}

double time_map(const TriangleMesh& cortex, const StimulationRecords& rec, const coil::Coil& coil, field::Device d,
                FieldMode f, std::map<std::string, double>& out, FarField far = FarField::Multipole) {
  MapOptions o;
  o.device = d;
  o.field = f;
  o.far_field = far;
  MotorMap m = compute_motor_map(cortex, rec, coil, o);
  if (m.timing_s.count("grid_tabulation")) out["grid_tabulation_s"] = m.timing_s["grid_tabulation"];
  return m.timing_s["field_and_statistics"];
}

}  // namespace

std::map<std::string, double> run_map_benchmark(const MapBenchmarkOptions& o) {
  std::map<std::string, double> r;
  // The peak of this benchmark alone, not of whatever ran before it in the process (the NumPy baselines
  // of an earlier repeat of `make bench`), so that each repeat's peak_rss_mb is its own.
  reset_peak_rss();
  TriangleMesh cortex = io::read_mesh(o.cortex), head = io::read_mesh(o.head);
  coil::Coil coil = coil::load_coil(o.coil);
  MappingSimulation sim;
  sim.hotspot_vertex = nearest_vertex(cortex, Eigen::Vector3d(-38, -22, 58));
  sim.n_pulses = 34;
  StimulationRecords rec = simulate_mapping(cortex, head, coil, sim);
  r["n_vertices"] = static_cast<double>(cortex.vertices.rows());
  r["n_pulses"] = 34;
  std::vector<std::pair<std::string, field::Device>> devices;
  if (opencl::available()) devices.push_back({"opencl", field::Device::OpenCL});
  if (o.cpu) devices.push_back({"cpu", field::Device::Cpu});
  for (auto& [name, d] : devices) {
    time_map(cortex, rec, coil, d, FieldMode::Grid, r);  // warm-up: builds programs, first-touch memory
    r["tau_full_cortex_s_" + name + "_grid"] = time_map(cortex, rec, coil, d, FieldMode::Grid, r);
    r["tau_full_cortex_s_" + name + "_exact"] = time_map(cortex, rec, coil, d, FieldMode::Exact, r);
    // The exact path before issue 17 (every ring's closed form), right after the current one.
    if (d == field::Device::OpenCL)
      r["tau_full_cortex_s_opencl_exact_direct"] =
          time_map(cortex, rec, coil, d, FieldMode::Exact, r, FarField::Direct);
  }
  if (o.large_n) {
    TriangleMesh region = nearest_region(cortex, cortex.vertices.row(sim.hotspot_vertex).transpose(), 100000);
    MappingSimulation big = sim;
    big.hotspot_vertex = nearest_vertex(region, cortex.vertices.row(sim.hotspot_vertex).transpose());
    big.n_pulses = 1000;
    StimulationRecords rec1000 = simulate_mapping(region, head, coil, big);
    r["n1000_vertices"] = static_cast<double>(region.vertices.rows());
    for (auto& [name, d] : devices) r["tau_n1000_s_" + name] = time_map(region, rec1000, coil, d, FieldMode::Grid, r);
    // The statistic alone at the same size (issue 14: <= 2 s), on a resident synthetic field matrix:
    // the tau kernels' work does not depend on the values, and the field of tau_n1000_s_* is not in it.
    StatsBenchmarkCase large;
    large.n_vertices = static_cast<size_t>(region.vertices.rows());
    large.n_pulses = 1000;
    large.cpu = o.cpu;
    for (const StatsTiming& t : run_stats_benchmark({large}, 1).timings)
      r["tau_n1000_statistic_s_" + t.device] = t.seconds;
  }
  if (o.uncertainty && opencl::available()) {
    MappingSimulation s100 = sim;
    s100.n_pulses = 100;
    const StimulationRecords rec100 = simulate_mapping(cortex, head, coil, s100);
    MapOptions mo;
    mo.device = field::Device::OpenCL;
    mo.statistics = {stats::Statistic::R2Sigmoid};
    r["r2_sigmoid_full_cortex_s"] = compute_motor_map(cortex, rec100, coil, mo).timing_s["field_and_statistics"];
    MapOptions po;
    po.device = field::Device::OpenCL;
    po.permutations = 1000;
    r["permutations_1000_full_cortex_s"] = compute_motor_map(cortex, rec, coil, po).timing_s["resampling"];
  }
  r["peak_rss_mb"] = peak_rss_mb();
  return r;
}

}  // namespace cm::bench
