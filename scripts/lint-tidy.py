#!/usr/bin/env python3
"""clang-tidy over lib/ (make lint-tidy): every lib/**/*.cpp with the build's compile_commands.json
and the repository's .clang-tidy, in parallel. A file whose text, project headers (lib/, kernels/,
followed through #include "..."), compile command and .clang-tidy are unchanged since its last clean
run is skipped (stamps in BUILD/clang-tidy-cache), so a re-run costs only what changed.
Usage: lint-tidy.py BUILD [-j N] [FILES...]; exit 1 and the findings on stderr when any."""
import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
SEARCH = [ROOT / "lib", ROOT / "kernels"]


def project_headers(path, seen):
    """Project headers reached from `path` through #include "..." (lib/ and kernels/ only)."""
    for name in INCLUDE.findall(path.read_text(errors="replace")):
        for base in [path.parent, *SEARCH]:
            h = (base / name).resolve()
            if h.is_file() and h not in seen:
                seen.add(h)
                project_headers(h, seen)
                break
    return seen


def key(path, command, config):
    h = hashlib.sha256(config + command.encode())
    for f in [path, *sorted(project_headers(path, set()))]:
        h.update(str(f).encode() + f.read_bytes())
    return h.hexdigest()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("-j", type=int, default=os.cpu_count())
    ap.add_argument("files", nargs="*")
    a = ap.parse_intermixed_args()
    build = Path(a.build).resolve()
    db = json.loads((build / "compile_commands.json").read_text())
    commands = {str(Path(e["file"]).resolve()): e.get("command") or " ".join(e["arguments"]) for e in db}
    files = [Path(f).resolve() for f in a.files] if a.files else sorted((ROOT / "lib").rglob("*.cpp"))
    config = (ROOT / ".clang-tidy").read_bytes()
    cache = build / "clang-tidy-cache"
    cache.mkdir(exist_ok=True)
    todo = []
    for f in files:
        if str(f) not in commands:
            print(f"lint-tidy: {f.relative_to(ROOT)} is not in {build}/compile_commands.json", file=sys.stderr)
            return 1
        k = key(f, commands[str(f)], config)
        if not (cache / k).exists():
            todo.append((f, k))

    def run(item):
        f, k = item
        r = subprocess.run(["clang-tidy", "--quiet", "-p", str(build), str(f)], capture_output=True, text=True)
        if r.returncode == 0:
            (cache / k).touch()
        return f, r

    failed = 0
    with ThreadPoolExecutor(max(1, a.j)) as pool:
        for _, r in pool.map(run, todo):
            if r.returncode != 0:
                failed += 1
                print(r.stdout, file=sys.stderr)
    print(f"lint-tidy: {len(files)} files, {len(files) - len(todo)} unchanged, {len(todo)} checked, "
          f"{failed} with findings")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
