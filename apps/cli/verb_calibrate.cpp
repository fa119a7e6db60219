// corticomap calibrate: one-step hand/eye + coil calibration ([Wang2018]; lib/calibration).
//   calibrate --method qr36|qr24|refined|robust --data cal.csv [--train 1:20] [--test 251:500] --out calib.json
//   calibrate --convergence [--data cal.csv | --seed S] [--methods qr36,qr24] [--n-min 5] [--n-max 250]
//             [--test 251:500] [--out table.json]
// The JSON holds X = ^E T_M, Y = ^E T_P, Z = ^R T_T (4x4, orthonormalised), X_raw, Y_raw, Z_raw (the
// linear solution), Z_probe for qr24 with probe data, and with --test the mean errors of Eqs 8-13.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibration/calibration_json.h"
#include "calibration/calibration_simulator.h"
#include "calibration/convergence.h"
#include "calibration/linear_calibration.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "verbs.h"

namespace cm::cli {

using namespace calibration;

namespace {

namespace po = boost::program_options;

std::vector<std::string> split_methods(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string m;
  while (std::getline(in, m, ','))
    if (!m.empty()) out.push_back(m);
  if (out.empty()) throw InputError("--methods: expected a comma-separated list such as qr36,qr24");
  return out;
}

void warn_non_rigid(const CalibrationData& data) {
  for (const auto& w : rigidity_warnings(data)) std::cerr << "corticomap calibrate: warning: " << w << "\n";
}

int run_single(const po::variables_map& vm) {
  if (!vm.count("data")) throw InputError("--data is required (calibration CSV, see --help)");
  if (!vm.count("out")) throw InputError("--out is required (calibration JSON)");
  OutputFiles outputs(option_paths(vm, {"data"}), option_paths(vm, {"out"}, true));
  const std::string method = vm["method"].as<std::string>();
  const CalibrationData data = read_calibration_csv(vm["data"].as<std::string>());
  warn_non_rigid(data);
  const RowRange train = vm.count("train") ? parse_row_range(vm["train"].as<std::string>(), data.size(), "--train")
                                           : RowRange{1, data.size()};
  const CalibrationResult r = calibrate(select_rows(data, train), method);
  if (r.condition > kPoorConditioning)
    std::cerr << "corticomap calibrate: warning: the linear system is poorly conditioned (condition number "
              << r.condition << " of the column-scaled D, well-spread poses give < 100): the robot rotations "
              << "of rows " << train.first << ":" << train.last << " span too little; expect large errors\n";
  nlohmann::json j = r;
  j["data"] = data.path;
  j["train_rows"] = {train.first, train.last};
  if (vm.count("test")) {
    const RowRange test = parse_row_range(vm["test"].as<std::string>(), data.size(), "--test");
    const CalibrationErrors e = evaluate(r, select_rows(data, test));
    j.update(nlohmann::json(e));
    j["test_rows"] = {test.first, test.last};
    j["errors_from"] = method == "refined" ? "rigid X, Y, Z" : "raw linear X, Y, Z (Eq. 8, then E orthonormalised)";
    std::printf("%s: e_t = %.4f mm (e_M %.4f, e_P %.4f, e_z %.4f), theta_t = %.4f deg on %zu test poses\n",
                method.c_str(), e.e_t, e.e_M, e.e_P, e.e_z, e.theta_t, e.poses);
  }
  write_output_text(vm["out"].as<std::string>(), j.dump(2) + "\n");
  outputs.commit();
  return 0;
}

// Table 1 of the paper: the translational rows at the n of each e_t statistic, the rotational
// rows at the n of each theta_t statistic.
void print_table1(const std::string& method, const std::vector<ConvergenceRow>& rows) {
  const auto te = convergence_statistics(rows, "e_t");
  const auto re = convergence_statistics(rows, "theta_t");
  std::printf("\n%s   (Table 1: statistics over n)\n%-14s", method.c_str(), "");
  for (const auto& s : te) std::printf("%10s", s.label.c_str());
  std::printf("\n");
  auto line = [](const char* name, const std::vector<ConvergenceStat>& st, double CalibrationErrors::*f) {
    std::printf("%-14s", name);
    for (const auto& s : st) std::printf("%10.4f", s.row.errors.*f);
    std::printf("\n");
  };
  auto line_n = [](const std::vector<ConvergenceStat>& st) {
    std::printf("%-14s", "P_n");
    for (const auto& s : st) std::printf("%10zu", s.row.n);
    std::printf("\n");
  };
  std::printf("translational error (mm)\n");
  line("e_trans[O_P]", te, &CalibrationErrors::e_P);
  line("e_trans[O_M]", te, &CalibrationErrors::e_M);
  line("e_z", te, &CalibrationErrors::e_z);
  line("e_t", te, &CalibrationErrors::e_t);
  line_n(te);
  std::printf("rotational error (deg)\n");
  line("theta_P", re, &CalibrationErrors::theta_P);
  line("theta_M", re, &CalibrationErrors::theta_M);
  line("theta_z", re, &CalibrationErrors::theta_z);
  line("theta_t", re, &CalibrationErrors::theta_t);
  line_n(re);
}

nlohmann::json threshold_json(const ConvergenceThreshold& t) {
  return {{"threshold", t.threshold},
          {"first_n", t.first_n < 0 ? nlohmann::json(nullptr) : nlohmann::json(t.first_n)},
          {"stays_below_from_n", t.stays_n < 0 ? nlohmann::json(nullptr) : nlohmann::json(t.stays_n)}};
}

int run_convergence(const po::variables_map& vm) {
  OutputFiles outputs(option_paths(vm, {"data"}), option_paths(vm, {"out"}, true));
  CalibrationData data;
  std::string source;
  if (vm.count("data")) {
    data = read_calibration_csv(vm["data"].as<std::string>());
    warn_non_rigid(data);
    source = data.path;
  } else {
    CalibrationSimulationOptions o;
    o.n = 500;
    o.seed = vm["seed"].as<std::uint64_t>();
    data = simulate_calibration(o).data;
    source = "simulated ([Wang2018] protocol, 500 poses, seed " + std::to_string(o.seed) + ")";
  }
  const ConvergenceDefaults d;
  const RowRange test =
      parse_row_range(vm.count("test") ? vm["test"].as<std::string>()
                                       : std::to_string(d.test.first) + ":" + std::to_string(d.test.last),
                      data.size(), "--test");
  const long n_min = vm["n-min"].as<long>(), n_max = vm["n-max"].as<long>();
  if (n_min < 3 || n_max < n_min) throw InputError("--n-min/--n-max: need 3 <= n-min <= n-max");
  const bool orthonormal = vm["orthonormal-errors"].as<bool>();
  std::printf("convergence: %s; train on rows 1..n for n = %ld..%ld, test on rows %zu..%zu; errors from %s\n",
              source.c_str(), n_min, n_max, test.first, test.last,
              orthonormal ? "orthonormalised X, Y, Z" : "raw linear X, Y, Z (Eq. 8)");
  nlohmann::json j;
  j["data"] = source;
  j["test_rows"] = {test.first, test.last};
  struct Thr {
    const char* which;
    double value;
    const char* unit;
  };
  const Thr thresholds[] = {{"e_t", 0.4, "mm"}, {"e_t", 0.3, "mm"}, {"theta_t", 0.2, "deg"}, {"theta_t", 0.17, "deg"}};
  std::ostringstream table3;
  table3 << "\nTable 3: convergence (first n below the threshold; n from which it stays below)\n";
  for (const auto& method : split_methods(vm["methods"].as<std::string>())) {
    const auto rows =
        convergence_run(data, method, static_cast<size_t>(n_min), static_cast<size_t>(n_max), test, !orthonormal);
    print_table1(method, rows);
    nlohmann::json mj;
    mj["per_n"] = rows;
    for (const char* which : {"e_t", "theta_t"}) {
      nlohmann::json st;
      for (const auto& s : convergence_statistics(rows, which)) st[s.label] = s.row;
      mj["statistics_" + std::string(which)] = st;
    }
    nlohmann::json tj = nlohmann::json::array();
    for (const auto& t : thresholds) {
      const ConvergenceThreshold c = convergence_threshold(rows, t.which, t.value);
      char buf[200];
      std::snprintf(buf, sizeof buf, "  %-8s %-8s < %-5g %-4s first n = %-6s stays below from n = %s\n", method.c_str(),
                    t.which, t.value, t.unit, c.first_n < 0 ? "none" : std::to_string(c.first_n).c_str(),
                    c.stays_n < 0 ? "none" : std::to_string(c.stays_n).c_str());
      table3 << buf;
      nlohmann::json x = threshold_json(c);
      x["error"] = t.which;
      tj.push_back(x);
    }
    mj["thresholds"] = tj;
    j["methods"][method] = mj;
  }
  std::cout << table3.str();
  if (vm.count("out")) write_output_text(vm["out"].as<std::string>(), j.dump(2) + "\n");
  outputs.commit();
  return 0;
}

}  // namespace

int run_calibrate(const std::vector<std::string>& args) {
  po::options_description opts("calibrate options");
  const ConvergenceDefaults d;
  opts.add_options()("method", po::value<std::string>()->default_value(kDefaultMethod),
                     "qr36, qr24, refined or robust")(
      "data", po::value<std::string>(), "calibration CSV: A11..A34, B11..B34[, C11..C34] per robot pose (mm)")(
      "train", po::value<std::string>(), "training rows FIRST:LAST (1-based, inclusive; default all)")(
      "test", po::value<std::string>(), "test rows FIRST:LAST: report the mean errors of Eqs 8-13 on them")(
      "out", po::value<std::string>(), "output JSON (with --convergence: optional, all per-n errors); '-': stdout")(
      "convergence", po::bool_switch(), "the paper's convergence study: n = n-min..n-max, Tables 1 and 3")(
      "methods", po::value<std::string>()->default_value("qr36,qr24"), "--convergence: methods to compare")(
      "n-min", po::value<long>()->default_value(long(d.n_min)), "--convergence: smallest n")(
      "n-max", po::value<long>()->default_value(long(d.n_max)), "--convergence: largest n")(
      "seed", po::value<std::uint64_t>()->default_value(1), "--convergence without --data: simulator seed")(
      "orthonormal-errors", po::bool_switch(), "--convergence: evaluate orthonormalised instead of raw linear X, Y, Z");
  po::variables_map vm;
  const char* usage =
      "corticomap calibrate --method qr36|qr24|refined|robust --data cal.csv [--train 1:20] [--test 251:500] "
      "--out calib.json\n       corticomap calibrate --convergence [--data cal.csv | --seed S] [--methods qr36,qr24]";
  if (parse_options(args, usage, opts, vm)) return 0;
  return vm["convergence"].as<bool>() ? run_convergence(vm) : run_single(vm);
}

}  // namespace cm::cli
