// corticomap bench <what>: the native throughput figures on this machine (lib -> bench/).
//   field  field kernels (OpenCL, CPU)
//   map    full-cortex tau maps (OpenCL, CPU; grid, exact), r2-sigmoid and 1000 permutations
//   plan   trajectory optimisation (see verb_bench_plan.cpp)
//   machine  the OpenCL device's limits and the cost model's bound per field path (bench/cost_model.h)
// The NumPy baselines are Python's: `python -m corticomap.bench field|map|plan` prints these
// figures (through the bindings) together with the baseline measured in the same run.
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench/cost_model.h"
#include "bench/field_benchmark.h"
#include "bench/machine_limits.h"
#include "bench/map_benchmark.h"
#include "core/data_dir.h"
#include "core/input_error.h"
#include "opencl/opencl_runtime.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

int run_bench_plan(const std::vector<std::string>& args);

namespace {

// The figures as one JSON object (non-finite values as null), or as a table.
void print_figures(const std::map<std::string, double>& r, bool json, const std::string& what) {
  if (json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r) j[k] = std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%-36s %14s\n", "figure", "value");
  for (const auto& [k, v] : r) std::printf("%-36s %14.4g\n", k.c_str(), v);
  std::printf("(NumPy baselines: python -m corticomap.bench %s)\n", what.c_str());
}

int bench_field(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  const bench::FieldBenchmarkOptions d;
  add_struct_options(opts, d);
  opts.add_options()("json", po::bool_switch(), "print one JSON object instead of a table");
  po::variables_map vm;
  if (parse_options(args, "corticomap bench field [--points N] [--seconds S] [--json]", opts, vm)) return 0;
  bench::FieldBenchmarkOptions o;
  read_struct_options(vm, o);
  print_figures(bench::run_field_benchmark(o), vm["json"].as<bool>(), "field");
  return 0;
}

int bench_map(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("cortex", po::value<std::string>()->default_value("meshes/cortex_327684.vtp"),
                     "full cortex (make build writes it)")(
      "head", po::value<std::string>()->default_value("meshes/fsaverage_head.vtp"), "scalp for the simulated sessions")(
      "coil", po::value<std::string>()->default_value(data_path("coils/MagStim-70.json")), "figure-of-eight coil")(
      "json", po::bool_switch(), "print one JSON object instead of a table");
  add_struct_options<bench::MapBenchmarkOptions>(opts);
  po::variables_map vm;
  if (parse_options(
          args,
          "corticomap bench map [--cortex M] [--head H] [--coil C] [--no-cpu] [--no-n1000] [--no-uncertainty] [--json]",
          opts, vm))
    return 0;
  bench::MapBenchmarkOptions o;
  o.cortex = vm["cortex"].as<std::string>();
  o.head = vm["head"].as<std::string>();
  o.coil = vm["coil"].as<std::string>();
  read_struct_options(vm, o);
  print_figures(bench::run_map_benchmark(o), vm["json"].as<bool>(), "map");
  return 0;
}

int bench_machine(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("json", po::bool_switch(), "print one JSON object instead of a table");
  po::variables_map vm;
  if (parse_options(args, "corticomap bench machine [--json]", opts, vm)) return 0;
  if (!opencl::available()) throw InputError("bench machine: no OpenCL device (the limits are the device's)");
  const bench::MachineLimits limits = bench::measure_machine_limits();
  if (vm["json"].as<bool>()) {
    print_figures(bench::cost_model_figures(limits), true, "machine");
    return 0;
  }
  std::printf(
      "device %s\n  triad %.3g GB/s, FMA %.3g GFLOP/s, sqrt %.3g/s, division %.3g/s, (sqrt, division) %.3g pairs/s\n",
      limits.device.c_str(), limits.triad_gb_s, limits.fma_gflop_s, limits.sqrt_per_s, limits.div_per_s,
      limits.sqrt_div_per_s);
  for (const bench::PathCost& c : bench::field_path_costs()) {
    const bench::PathBound b = bench::path_bound(c, limits);
    std::printf("  %-8s bound %10.4g per s (limited by %s; %s)\n", c.name.c_str(), b.per_s, b.limited_by.c_str(),
                c.counted.c_str());
  }
  return 0;
}

}  // namespace

int run_bench(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: corticomap bench field|map|plan|machine [options]   (bench <what> --help)\n";
    return args.empty() ? 2 : 0;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "field") return bench_field(rest);
  if (args[0] == "map") return bench_map(rest);
  if (args[0] == "plan") return run_bench_plan(rest);
  if (args[0] == "machine") return bench_machine(rest);
  throw InputError("unknown benchmark '" + args[0] + "' (expected field, map, plan or machine)");
}

}  // namespace cm::cli
