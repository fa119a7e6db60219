#!/usr/bin/env bash
# make test-install: what a user does, in a fresh venv: `pip install .` (scikit-build-core builds the
# extension and the CLI against the system C++ libraries), then
#   python -c "import corticomap, numpy"  (numpy >= 2), the package imported from the venv,
#   the Python tests against the installed package, with the venv's `corticomap` CLI.
# The viewer is not part of the pip package: test_viewer.py is left out.
# The build folder (build-pip) is kept so that a second run only relinks; ccache is used when present.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
venv="$work/venv"
py=/usr/bin/python3
[ -x "$py" ] || py="$(command -v python3)"
"$py" -m venv "$venv"
"$venv/bin/python" -m pip install -q --upgrade pip
settings=()
if command -v ccache >/dev/null; then
  settings+=(--config-settings=cmake.define.CMAKE_CXX_COMPILER_LAUNCHER=ccache
             --config-settings=cmake.define.CMAKE_C_COMPILER_LAUNCHER=ccache)
fi
start=$(date +%s)
# The generator of `make build`, so that ccache finds the same compile commands.
CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL="${JOBS:-2}" \
  "$venv/bin/python" -m pip install -q "${settings[@]}" "$root"
echo "test-install: pip install . took $(( $(date +%s) - start )) s"
cd "$work"  # nothing of the checkout on sys.path
"$venv/bin/python" - <<'PY'
import sys, numpy, corticomap
print("numpy", numpy.__version__, "corticomap from", corticomap.__file__)
assert int(numpy.__version__.split(".")[0]) >= 2, "numpy < 2"
assert corticomap.__file__.startswith(sys.prefix), "corticomap not imported from the venv"
print("data directory", corticomap.data_directory())
assert corticomap.data_directory().startswith(sys.prefix)
PY
[ -x "$venv/bin/corticomap" ] || { echo "test-install: no corticomap CLI in the venv" >&2; exit 1; }
"$venv/bin/corticomap" plan fk --robot kuka-kr6-r700 --joints 0,-90,90,0,0,0 >/dev/null
# Test-only requirements (scipy, magpylib, ...) from requirements.txt; numpy stays >= 2.
"$venv/bin/python" -m pip install -q -r "$root/requirements.txt"
"$venv/bin/python" -c "import numpy, sys; sys.exit(int(numpy.__version__.split('.')[0]) < 2)" ||
  { echo "test-install: requirements.txt moved numpy below 2" >&2; exit 1; }
CORTICOMAP_TEST_INSTALLED=1 CORTICOMAP_CLI="$venv/bin/corticomap" "$venv/bin/python" -m pytest -q -p no:cacheprovider \
  --rootdir "$root/test/python" "$root/test/python" --ignore "$root/test/python/test_viewer.py"
echo "test-install: ok"
