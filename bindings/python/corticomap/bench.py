"""Benchmarks with their baselines in the same run: python -m corticomap.bench <what> [--json]

  field           native field kernels (OpenCL, CPU) and the NumPy baseline of the segment formula
  field-baseline  the NumPy baseline alone (used by `corticomap bench field`)
  plan            trajectory optimisation (corticomap.bench_plan)
  map             mapping throughput and its NumPy baseline (corticomap.bench_map)
  map-baseline    the NumPy tau-b baseline alone (used by `corticomap bench map`)
  all             field, map and plan, repeated (--repeats 5) with the baselines interleaved: medians,
                  spreads, machine and load (corticomap.bench_suite; `make bench`, docs/benchmarks.md)
"""
import argparse
import json
import sys
import time

import numpy as np


def segment_benchmark_coil():
    """The 2304-segment figure-of-eight of bench/field_benchmark.cpp, as (a, b) arrays in mm."""
    a, b = [], []
    for wing in (0, 1):
        cx, sense = (45.0, 1.0) if wing else (-45.0, -1.0)
        for t in range(9):
            r = 26 + 2.25 * t
            t0 = 2 * np.pi * np.arange(128) / 128
            t1 = 2 * np.pi * (np.arange(128) + 1) / 128
            a.append(np.stack([cx + r * np.cos(t0), sense * r * np.sin(t0), np.zeros(128)], 1))
            b.append(np.stack([cx + r * np.cos(t1), sense * r * np.sin(t1), np.zeros(128)], 1))
    return np.concatenate(a), np.concatenate(b)


def numpy_segment_potential(points, a, b, chunk=64):
    """A (T*m per A) of straight segments a->b at points, vectorised over segments and points:
    A = 1e-7 u ln((R1 + R2 + L) / (R1 + R2 - L)) (Hanson & Hirshman 2002), the same closed form
    as kernels/segment_field.h, written independently in NumPy as the benchmark baseline."""
    ab = b - a
    L = np.linalg.norm(ab, axis=1)
    u = ab / L[:, None]
    out = np.empty_like(points)
    for s in range(0, len(points), chunk):
        p = points[s:s + chunk, None, :]
        R1 = np.linalg.norm(p - a[None], axis=2)
        R2 = np.linalg.norm(p - b[None], axis=2)
        ratio = np.log((R1 + R2 + L) / (R1 + R2 - L))
        out[s:s + chunk] = 1e-7 * ratio @ u
    return out


def field_baseline(n_points=2000, min_seconds=0.5):
    a, b = segment_benchmark_coil()
    rng = np.random.default_rng(12)
    pts = np.column_stack([rng.uniform(-60, 60, n_points), rng.uniform(-60, 60, n_points),
                           rng.uniform(10, 60, n_points)])
    numpy_segment_potential(pts[:64], a, b)
    start, calls = time.perf_counter(), 0
    while True:
        numpy_segment_potential(pts, a, b)
        calls += 1
        elapsed = time.perf_counter() - start
        if elapsed >= min_seconds:
            break
    return {"segment_points_per_s_numpy": calls * n_points * len(a) / elapsed, "numpy_points": n_points,
            "n_segments": len(a)}


def field(points=100000, seconds=0.5):
    from . import field as _field
    result = dict(_field.benchmark(points=points, seconds=seconds))
    result.update(field_baseline(min_seconds=seconds))
    if "segment_points_per_s_opencl" in result:
        result["speedup_opencl_vs_numpy"] = result["segment_points_per_s_opencl"] / result["segment_points_per_s_numpy"]
    return result


def _print(result, as_json):
    if as_json:
        print(json.dumps(result))
    else:
        for k in sorted(result):
            print(f"{k:34s} {result[k]:14.4g}")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m corticomap.bench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    if argv is None:
        argv = sys.argv[1:]
    if argv and argv[0] == "all":
        from . import bench_suite
        return bench_suite.main(list(argv[1:]))
    parser.add_argument("what", choices=["field", "field-baseline", "plan", "map", "map-baseline", "all"])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--points", type=int, default=100000, help="field points per call (field)")
    parser.add_argument("--seconds", type=float, default=0.5, help="minimum time per figure")
    args, rest = parser.parse_known_args(argv)
    if args.what == "field":
        _print(field(args.points, args.seconds), args.json)
    elif args.what == "field-baseline":
        _print(field_baseline(min_seconds=args.seconds), args.json)
    elif args.what == "plan":
        from . import bench_plan
        return bench_plan.run(args.json, *rest) if rest else bench_plan.run(args.json)
    elif args.what in ("map", "map-baseline"):
        from . import bench_map
        return bench_map.run(args.json, rest + (["--baseline-only"] if args.what == "map-baseline" else []))
    return 0


if __name__ == "__main__":
    sys.exit(main())
