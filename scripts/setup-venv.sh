#!/usr/bin/env bash
# Creates .venv (Debian's python3, the interpreter pybind11 builds against) and installs the
# Python requirements when requirements.txt changed. Puts bindings/python on the venv's path so
# `import corticomap` finds the package and the compiled module built next to it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="$root/.venv"
py=/usr/bin/python3
[ -x "$py" ] || py="$(command -v python3)"
if [ ! -x "$venv/bin/python" ]; then
  "$py" -m venv "$venv"
fi
stamp="$venv/.requirements.stamp"
if [ ! -f "$stamp" ] || ! cmp -s "$root/requirements.txt" "$stamp"; then
  "$venv/bin/python" -m pip install -q --upgrade pip >&2
  "$venv/bin/python" -m pip install -q -r "$root/requirements.txt" >&2
  cp "$root/requirements.txt" "$stamp"
fi
site="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
echo "$root/bindings/python" > "$site/corticomap.pth"
# The venv is a prefix like an installed one: share/corticomap holds the shipped data (core/data_dir.h).
mkdir -p "$venv/share/corticomap"
for d in coils robots; do ln -sfn "$root/$d" "$venv/share/corticomap/$d"; done
