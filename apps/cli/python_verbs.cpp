#include "python_verbs.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace cm::cli {

const std::vector<PythonVerb>& python_verbs() {
  static const std::vector<PythonVerb> table = {
      {"emg", "EMG -> MEP amplitudes, latencies and QC (MNE): 'emg --help'"},
      {"session", "real sessions: 'session import --navigator FILE [--emg FILE] --out stimuli.csv', 'session export'"},
      {"study",
       "study store and study maps: 'study init|add-subject|add-session|import-session|add-target|"
       "targets|list|map|group-map|export STORE' (docs/study.md)"},
  };
  return table;
}

int forward_to_python(const std::string& verb, char** argv_rest, int n_rest) {
  const char* env = std::getenv("CORTICOMAP_PYTHON");
  const std::string python = env && *env ? env : CORTICOMAP_PYTHON_EXECUTABLE;
  std::vector<std::string> args = {python, "-m", "corticomap.cli", verb};
  for (int i = 0; i < n_rest; ++i) args.emplace_back(argv_rest[i]);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  std::cerr << "corticomap " << verb << ": cannot run the Python interpreter '" << python << "' ("
            << std::strerror(errno) << "); set CORTICOMAP_PYTHON to a Python with the corticomap package\n";
  return 1;
}

}  // namespace cm::cli
