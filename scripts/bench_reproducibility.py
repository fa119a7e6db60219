#!/usr/bin/env python3
"""Whether a second `make bench` reproduces the first: which medians of LATER fall inside the min-max
of EARLIER (both the JSON that `make bench` writes to out/bench/bench.json; copy the first away before
the second run). Prints the count and every figure outside, with how far its median moved.

    .venv/bin/python scripts/bench_reproducibility.py run1.json run2.json
"""
import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bindings" / "python"))
from corticomap.bench_suite import previous_run  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("earlier")
    p.add_argument("later")
    a = p.parse_args()
    runs = []
    for path in (a.earlier, a.later):
        try:
            with open(path, encoding="utf-8") as f:
                runs.append(json.load(f))
        except (OSError, json.JSONDecodeError) as e:
            print(f"bench_reproducibility: {path}: {e}", file=sys.stderr)
            return 2
    r = previous_run(*runs)
    n = len(r["inside"]) + len(r["outside"])
    print(f"{len(r['inside'])} of {n} medians of {a.later} fall inside the min-max of {a.earlier}")
    for key, median, lo, hi, distance in r["outside"]:
        moved = f"{distance * 100:+.1f} %" if distance is not None else "from 0"
        print(f"  {key:45s} {median:.4g} outside {lo:.4g} - {hi:.4g} ({moved})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
