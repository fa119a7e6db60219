#include "bench/stats_benchmark.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "opencl/internal/runtime.h"
#include "opencl/opencl_runtime.h"
#include "stats/internal/stats_device.h"
#include "stats/kendall_tau_b.h"
#include "stats/stats_cpu.h"
#include "stats/stats_opencl.h"

namespace cm::bench {

using namespace stats;
namespace {

// splitmix64 of (vertex, pulse): the same value whichever layout or precision asks for it.
float field_value(size_t v, int i) {
  uint64_t z = (static_cast<uint64_t>(v) << 20) ^ static_cast<uint64_t>(i) ^ 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return 0.1f + 1.9f * static_cast<float>((z >> 40) * (1.0 / 16777216.0));
}

std::vector<double> responses(int n) {
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) y[i] = std::exp(2.0 * field_value(0, i)) + 0.3 * field_value(7, i);
  return y;
}

template <class F>
double best_time(int repeats, F&& run) {
  double best = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

std::string method_name(const StatsBenchmarkCase& c, bool opencl) {
  if (c.stat != Statistic::Kendall) return statistic_name(c.stat);
  return resolve_kendall_method(c.kendall, c.n_pulses, opencl) == KendallMethod::Pairs ? "pairs" : "merge";
}

StatsTiming time_opencl(const StatsBenchmarkCase& c, const PreparedResponses& y, int repeats) {
  auto& rt = opencl::runtime();
  const size_t V = c.n_vertices;
  cl::Buffer bx;
  {
    std::vector<float> x(V * c.n_pulses);
    for (int i = 0; i < c.n_pulses; ++i)
      for (size_t v = 0; v < V; ++v) x[i * V + v] = field_value(v, i);
    bx = opencl::upload(x);
  }
  const cl::Buffer out = opencl::device_buffer<float>(V, CL_MEM_WRITE_ONLY);
  const DeviceResponses d = upload_responses(y);
  StatOptions o;
  o.kendall = c.kendall;
  auto run = [&] {
    statistic_map_opencl(c.stat, d, bx, V, out, 0, o);
    opencl::check(rt.queue.finish(), "benchmark");
  };
  run();  // builds the program, first-touch of the buffers
  StatsTiming t{c, "opencl", method_name(c, true), best_time(repeats, run), 0};
  std::vector<double> res(V);
  opencl::read_floats(out, V, res.data(), "benchmark read");
  t.checksum = std::accumulate(res.begin(), res.end(), 0.0);
  return t;
}

StatsTiming time_cpu(const StatsBenchmarkCase& c, const PreparedResponses& y, int repeats) {
  const size_t V = c.n_vertices;
  std::vector<double> x(V * c.n_pulses);
  for (size_t v = 0; v < V; ++v)
    for (int i = 0; i < c.n_pulses; ++i) x[v * c.n_pulses + i] = field_value(v, i);
  StatOptions o;
  o.kendall = c.kendall;
  std::vector<double> map;
  auto run = [&] { map = statistic_map_cpu(c.stat, y, vertex_major(x.data(), V, c.n_pulses), o); };
  StatsTiming t{c, "cpu", method_name(c, false), best_time(repeats, run), 0};
  t.checksum = std::accumulate(map.begin(), map.end(), 0.0);
  return t;
}

}  // namespace

std::vector<StatsBenchmarkCase> default_stats_benchmark_cases() {
  StatsBenchmarkCase full, large;
  full.n_vertices = 327684;
  full.n_pulses = 34;
  large.n_vertices = 100000;
  large.n_pulses = 1000;
  return {full, large};
}

StatsBenchmark run_stats_benchmark(const std::vector<StatsBenchmarkCase>& cases, int repeats) {
  StatsBenchmark b;
  b.cpu_threads = omp_get_max_threads();
  const bool have_cl = opencl::available();
  if (have_cl) b.opencl_device = opencl::device_name();
  for (const StatsBenchmarkCase& c : cases) {
    if (c.stat == Statistic::CoG) continue;  // no field matrix: see centre_of_gravity.h
    const PreparedResponses y = prepare_responses(responses(c.n_pulses));
    if (c.opencl && have_cl) b.timings.push_back(time_opencl(c, y, repeats));
    if (c.cpu) b.timings.push_back(time_cpu(c, y, repeats));
  }
  return b;
}

void to_json(nlohmann::json& j, const StatsBenchmark& b) {
  j = {{"opencl_device", b.opencl_device}, {"cpu_threads", b.cpu_threads}, {"timings", nlohmann::json::array()}};
  for (const StatsTiming& t : b.timings)
    j["timings"].push_back({{"stat", statistic_name(t.c.stat)}, {"device", t.device}, {"method", t.method},
                            {"n_vertices", t.c.n_vertices}, {"n_pulses", t.c.n_pulses}, {"seconds", t.seconds},
                            {"checksum", t.checksum}});
}

}  // namespace cm::bench
