#!/usr/bin/env python3
"""Before/after mapping throughput of two builds, interleaved in one run, with the NumPy tau-b baseline
in every repeat (how docs/benchmarks.md's issue-17 figures were measured):

  .venv/bin/python scripts/bench_compare_builds.py --before /path/to/old/checkout --after . --repeats 5

Each repeat runs `corticomap bench map --no-cpu --no-n1000 --no-uncertainty --json` of the `before`
build, then of the `after` build (each from its checkout, on its meshes/), then times the NumPy baseline
(corticomap.bench_map) on the same field matrix; ratios are formed within each repeat and summarised
as median (min - max). With --field, `corticomap bench field --json` of both builds and the NumPy segment
baseline join each repeat. With --field-only, each repeat is `python -m corticomap.bench field --json` of the
`before` package, then of the `after` one (each checkout's bindings/python on PYTHONPATH, so each run
times its own NumPy baseline next to its kernels), and no map. The load average is printed with the
figures; --out writes every run as JSON.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path


def native(root, what, *args):
    r = subprocess.run([str(Path(root) / "build" / "bin" / "corticomap"), "bench", what, *args, "--json"],
                       cwd=root, capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        raise SystemExit(f"{root}: corticomap bench {what} failed:\n{r.stderr}")
    return json.loads(r.stdout)


def python_field(root):
    env = dict(os.environ, PYTHONPATH=str(Path(root).resolve() / "bindings" / "python"))
    r = subprocess.run([sys.executable, "-m", "corticomap.bench", "field", "--json"], cwd=root, env=env,
                       capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        raise SystemExit(f"{root}: python -m corticomap.bench field failed:\n{r.stderr}")
    return json.loads(r.stdout)


FIELD_KEYS = ("segment_points_per_s_opencl", "ring_points_per_s_opencl", "dipole_points_per_s_opencl",
              "grid_points_per_s_opencl", "segment_fraction_of_bound_opencl", "ring_fraction_of_bound_opencl",
              "dipole_fraction_of_bound_opencl", "speedup_opencl_vs_numpy", "segment_points_per_s_numpy",
              "machine_fma_gflop_s", "machine_sqrt_div_per_s")


def interleaved(a, one_repeat):
    """a.repeats runs of one_repeat() (a dict), each with the 1-minute load average before and after it;
    written to a.out (JSON) when given, the loads printed."""
    runs = []
    for _ in range(a.repeats):
        load_before = os.getloadavg()[0]
        runs.append({"load_before": load_before, **one_repeat(), "load_after": os.getloadavg()[0]})
    if a.out:
        Path(a.out).write_text(json.dumps(runs, indent=1) + "\n")
    print("load average (1 min) before/after each repeat:",
          ", ".join(f"{r['load_before']:.1f}/{r['load_after']:.1f}" for r in runs))
    return runs


def field_only(a):
    runs = interleaved(a, lambda: {side: python_field(getattr(a, side)) for side in ("before", "after")})
    for k in FIELD_KEYS:
        for side in ("before", "after"):
            if all(k in r[side] for r in runs):
                print(f"{side + ' ' + k:48s} {summary([r[side][k] for r in runs])}")
    for k in ("segment_points_per_s_opencl", "ring_points_per_s_opencl", "dipole_points_per_s_opencl"):
        print(f"{'after / before ' + k:48s} {summary([r['after'][k] / r['before'][k] for r in runs])}")


def summary(values):
    v = sorted(values)
    return f"{statistics.median(v):.4g} ({v[0]:.4g} - {v[-1]:.4g})"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--before", required=True, help="checkout with the baseline build (build/bin/corticomap)")
    p.add_argument("--after", default=".", help="checkout with the measured build")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--field", action="store_true", help="also bench field of both builds")
    p.add_argument("--field-only", action="store_true",
                   help="only python -m corticomap.bench field of both packages (with their NumPy baselines)")
    p.add_argument("--out", help="write every repeat's figures here (JSON)")
    a = p.parse_args()
    if a.field_only:
        return field_only(a)
    from corticomap import bench, bench_map

    root = Path(a.after)
    X, y = bench_map.baseline_inputs(str(root / "meshes/cortex_327684.vtp"), str(root / "meshes/fsaverage_head.vtp"),
                                     str(root / "coils/MagStim-70.json"))

    def one_repeat():
        run = {side: native(getattr(a, side), "map", "--no-cpu", "--no-n1000", "--no-uncertainty")
               for side in ("before", "after")}
        run["numpy_tau_s"] = bench_map.time_baseline(X, y)["tau_full_cortex_s_numpy_baseline"]
        if a.field:
            for side in ("before", "after"):
                run[side + "_field"] = native(getattr(a, side), "field")
            run["numpy_segment"] = bench.field_baseline()["segment_points_per_s_numpy"]
        return run

    runs = interleaved(a, one_repeat)
    grid, exact = "tau_full_cortex_s_opencl_grid", "tau_full_cortex_s_opencl_exact"
    rows = [(f"{side} {k}", [r[side][k] for r in runs]) for side in ("before", "after") for k in (grid, exact)]
    if all("tau_full_cortex_s_opencl_exact_direct" in r["after"] for r in runs):
        rows.append(("after tau_full_cortex_s_opencl_exact_direct",
                     [r["after"]["tau_full_cortex_s_opencl_exact_direct"] for r in runs]))
    rows += [("numpy tau-b s", [r["numpy_tau_s"] for r in runs]),
             ("numpy / before grid", [r["numpy_tau_s"] / r["before"][grid] for r in runs]),
             ("numpy / after grid", [r["numpy_tau_s"] / r["after"][grid] for r in runs]),
             ("before / after grid", [r["before"][grid] / r["after"][grid] for r in runs]),
             ("before / after exact", [r["before"][exact] / r["after"][exact] for r in runs])]
    if a.field:
        for k in ("segment_points_per_s_opencl", "ring_points_per_s_opencl", "dipole_points_per_s_opencl",
                  "grid_points_per_s_opencl", "ring_fraction_of_bound_opencl", "dipole_fraction_of_bound_opencl"):
            for side in ("before", "after"):
                rows.append((f"{side} {k}", [r[side + "_field"][k] for r in runs]))
        for side in ("before", "after"):
            rows.append((f"{side} segments / numpy",
                         [r[side + "_field"]["segment_points_per_s_opencl"] / r["numpy_segment"] for r in runs]))
    for name, values in rows:
        print(f"{name:48s} {summary(values)}")


if __name__ == "__main__":
    main()
