#include "verbs.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "core/input_error.h"

namespace cm::cli {

int run_field(const std::vector<std::string>& args);
int run_coil(const std::vector<std::string>& args);
int run_bench(const std::vector<std::string>& args);
int run_simulate(const std::vector<std::string>& args);
int run_map(const std::vector<std::string>& args);
int run_next_site(const std::vector<std::string>& args);
int run_plan(const std::vector<std::string>& args);
int run_calibrate(const std::vector<std::string>& args);
int run_headmodel(const std::vector<std::string>& args);
int run_register(const std::vector<std::string>& args);

const std::vector<Verb>& verbs() {
  static const std::vector<Verb> table = {
      {"field", run_field, "E, B or A of a coil at points (CSV in, CSV out)"},
      {"coil", run_coil, "coil models: 'coil info FILE', 'coil generate ...'"},
      {"map", run_map, "motor-cortex maps: Kendall tau-b and more per vertex, hotspots (the main job)"},
      {"next-site", run_next_site,
       "adaptive mapping: rank candidate coil poses by how well they separate the leading hotspots so far"},
      {"simulate", run_simulate, "synthetic data sets: 'simulate <what> --help'"},
      {"calibrate", run_calibrate, "hand/eye + coil calibration: QR36, QR24, refined, robust; --convergence"},
      {"plan", run_plan,
       "robot kinematics, coil targets, grids, trajectories, optimal paths: 'plan fk|ik|path|target|grid|trajectory'"},
      {"headmodel", run_headmodel, "virtual head surface from an MRI (--mri) or digitised scalp points (--points)"},
      {"register", run_register, "head-to-image registration: landmarks (Horn), ICP, 3 x RMS outlier deletion"},
      {"bench", run_bench,
       "native throughput: 'bench field|map|plan|machine' (NumPy baselines: python -m corticomap.bench)"},
  };
  return table;
}

int run_sub_verb(const std::string& verb, const std::vector<Verb>& table, const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: corticomap " << verb << " <what> [options]\n\n";
    for (const auto& s : table) std::cout << "  " << s.name << "  " << s.summary << "\n";
    return args.empty() ? 2 : 0;
  }
  for (const auto& s : table)
    if (args[0] == s.name) return s.run(std::vector<std::string>(args.begin() + 1, args.end()));
  throw InputError("unknown " + verb + " sub-verb '" + args[0] + "' (corticomap " + verb + " --help lists them)");
}

std::vector<double> option_numbers(const boost::program_options::variables_map& vm, const std::string& option,
                                   size_t expected) {
  const std::string text = vm[option].as<std::string>();
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  if (!in.eof() || v.size() != expected || !std::all_of(v.begin(), v.end(), [](double y) { return std::isfinite(y); }))
    throw InputError("--" + option + ": expected " + std::to_string(expected) +
                     " finite numbers separated by commas, got '" + text + "'");
  return v;
}

std::string numbers_text(std::initializer_list<double> values) {
  std::ostringstream ss;
  ss.precision(12);
  bool first = true;
  for (double x : values) ss << (first ? "" : ",") << x, first = false;
  return ss.str();
}

bool parse_options(const std::vector<std::string>& args, const std::string& usage,
                   const boost::program_options::options_description& options,
                   boost::program_options::variables_map& vm,
                   const boost::program_options::positional_options_description* positional) {
  namespace po = boost::program_options;
  po::options_description all = options;
  all.add_options()("help,h", "show this help");
  try {
    po::command_line_parser parser(args);
    parser.options(all);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << all << "\n";
      return true;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(e.what()) + "\nusage: " + usage + " (see --help)");
  }
  return false;
}

std::vector<NamedPath> option_paths(const boost::program_options::variables_map& vm,
                                    const std::vector<std::string>& options, bool stdout_allowed) {
  std::vector<NamedPath> out;
  for (const auto& name : options)
    if (vm.count(name)) out.push_back({"--" + name, vm[name].as<std::string>(), stdout_allowed});
  return out;
}

}  // namespace cm::cli
