#pragma once
// Verbs implemented in Python (EMG through MNE, sessions, ...): `corticomap <verb> args` replaces
// itself (execvp) by `<python> -m corticomap.cli <verb> args`, so exit codes and output are the
// Python CLI's (bindings/python/corticomap/cli.py: 2 for bad input). The interpreter is
// $CORTICOMAP_PYTHON, else the Python_EXECUTABLE the build was configured with (the project's .venv).
#include <string>
#include <vector>

namespace cm::cli {

struct PythonVerb {
  const char* name;
  const char* summary;
};

// The forwarded verbs (listed by `corticomap --help`).
const std::vector<PythonVerb>& python_verbs();

// Does not return on success; returns 1 with a message on stderr when the interpreter cannot run.
int forward_to_python(const std::string& verb, char** argv_rest, int n_rest);

}  // namespace cm::cli
