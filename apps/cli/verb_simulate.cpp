// corticomap simulate <what> ...: synthetic data sets for checking and planning. Each <what> is
// one run_simulate_<what> function in verb_simulate_<what>.cpp, listed in the table below; `targeting`
// is implemented in Python (corticomap.targeting) and forwarded to `python -m corticomap.cli simulate`.
#include "python_verbs.h"
#include "verbs.h"

namespace cm::cli {

int run_simulate_calibration(const std::vector<std::string>& args);
int run_simulate_mapping(const std::vector<std::string>& args);
int run_simulate_digitization(const std::vector<std::string>& args);
int run_simulate_compensation(const std::vector<std::string>& args);
int run_simulate_contact(const std::vector<std::string>& args);

namespace {
int run_simulate_targeting(const std::vector<std::string>& args) {
  std::vector<std::string> rest = {"targeting"};
  rest.insert(rest.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : rest) argv.push_back(a.data());
  return forward_to_python("simulate", argv.data(), static_cast<int>(argv.size()));
}

const std::vector<Verb>& simulations() {
  static const std::vector<Verb> table = {
      {"calibration", run_simulate_calibration, "robot/marker/probe poses, [Wang2018]'s protocol"},
      {"mapping", run_simulate_mapping, "a motor-mapping session: coil sites around a planted hotspot, sigmoid MEPs"},
      {"digitization", run_simulate_digitization, "digitised scalp points + landmarks for registration (hat + face)"},
      {"compensation", run_simulate_compensation,
       "the motion-compensation loop: robot limits, tracker rate/noise/dropouts, head motion scripts, safety"},
      {"contact", run_simulate_contact, "the force-sensor approach to the head: contact -> stop, back off 1 mm"},
      {"targeting", run_simulate_targeting,
       "end-to-end targeting accuracy: calibration + registration + tracker/robot noise (Python, Table 6.4)"},
  };
  return table;
}
}  // namespace

int run_simulate(const std::vector<std::string>& args) { return run_sub_verb("simulate", simulations(), args); }

}  // namespace cm::cli
