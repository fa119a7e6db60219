// corticomap simulate calibration --n 500 --seed S --out cal.csv [--truth truth.json]: the qr36
// paper's simulated-data protocol (lib/calibration/calibration_simulator.h), written in the
// calibration CSV format; --truth writes the true X, Y, Z.
#include <nlohmann/json.hpp>

#include "calibration/calibration_json.h"

#include "calibration/calibration_simulator.h"
#include "core/input_error.h"
#include "core/output_files.h"
#include "struct_options.h"
#include "verbs.h"

namespace cm::cli {

using namespace calibration;

int run_simulate_calibration(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  CalibrationSimulationOptions o;
  long n = 500;
  std::string out, truth;
  po::options_description opts("simulate calibration options");
  opts.add_options()("n", po::value<long>(&n)->default_value(500), "number of robot poses")(
      "out", po::value<std::string>(&out)->required(), "output CSV (A11..A34, B11..B34, C11..C34)")(
      "truth", po::value<std::string>(&truth), "also write the true X, Y, Z as JSON");
  add_struct_options(opts, o);
  po::variables_map vm;
  if (parse_options(args, "corticomap simulate calibration --n 500 --seed S --out cal.csv [--truth truth.json]", opts,
                    vm))
    return 0;
  read_struct_options(vm, o);
  if (n < 1) throw InputError("--n must be at least 1, got " + std::to_string(n));
  o.n = static_cast<size_t>(n);
  OutputFiles outputs({}, option_paths(vm, {"out", "truth"}));
  const SimulatedCalibration s = simulate_calibration(o);
  if (!truth.empty()) {
    const nlohmann::json j = s;
    write_output_text(truth, j.dump(2) + "\n");
  }
  write_calibration_csv(out, s.data);
  outputs.commit();
  return 0;
}

}  // namespace cm::cli
