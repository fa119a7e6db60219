#!/usr/bin/env bash
# make test-consumer: `cmake --install` into a temporary prefix, then, against that prefix only,
#  - build test/consumer (find_package(corticomap), corticomap::field) and run it: a loop's axial B
#    against the closed form, and E of the shipped MagStim-70 coil (data from the installed data
#    directory, located through corticomap_DATA_DIR of the package config);
#  - run the installed CLI on the same points (it finds its data next to itself) and compare E;
#  - load a shipped robot by name with the installed CLI (PREFIX/share/corticomap/robots).
# CORTICOMAP_DATA_DIR is unset throughout, so no path of this checkout can be used by accident.
set -euo pipefail
build="${1:-build}"
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
unset CORTICOMAP_DATA_DIR CORTICOMAP_SOURCE_DIR
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root/test/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  "${launcher[@]}" >/dev/null
cmake --build "$work/consumer" -j"${JOBS:-2}" >/dev/null
# Run from an empty folder so no relative path can reach this checkout.
cd "$work"
points=(0,0,20 12.5,-7,25 -30,10,15)
"$work/consumer/consumer" "${points[@]}" >"$work/consumer.txt"
cat "$work/consumer.txt"
{ echo x,y,z; printf '%s\n' "${points[@]}"; } >"$work/points.csv"
"$prefix/bin/corticomap" field --coil "$prefix/share/corticomap/coils/MagStim-70.json" --points "$work/points.csv" \
  --device cpu --out "$work/cli.csv" 2>/dev/null
python3 - "$work/consumer.txt" "$work/cli.csv" <<'PY'
import csv, sys
lib = [[float(v) for v in line.split()[1:]] for line in open(sys.argv[1]) if line.startswith("E ")]
cli = [[float(r[k]) for k in ("Ex", "Ey", "Ez")] for r in csv.DictReader(open(sys.argv[2]))]
assert len(lib) == len(cli) == 3, (lib, cli)
worst = max(abs(a - b) / max(1e-12, max(map(abs, q))) for p, q in zip(lib, cli) for a, b in zip(p, q))
print(f"consumer vs installed CLI, E at {len(lib)} points: max relative difference {worst:.2e}")
assert worst < 1e-8, "consumer and CLI disagree"
PY
"$prefix/bin/corticomap" plan fk --robot kuka-kr6-r700 --joints 0,-90,90,0,0,0 >/dev/null
echo "installed CLI loads shipped robot kuka-kr6-r700 from $prefix/share/corticomap: ok"
echo "test-consumer: ok"
