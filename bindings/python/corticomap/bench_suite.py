"""The whole benchmark, repeated, with its baselines interleaved: `python -m corticomap.bench all`
(`make bench`), the source of the tables in docs/benchmarks.md.

Each repeat runs, in this order, the field benchmark (native figures of bench/field_benchmark.h) and the
NumPy segment baseline, the mapping benchmark (bench/map_benchmark.h) and the NumPy tau-b baseline, and
the planning benchmark (bench/plan_benchmark.h). A load change on a shared machine therefore hits the
measured path and its baseline alike; ratios are formed within each repeat, then summarised.

Every figure is reported as the median of the repeats with min, max, the quartiles and the relative
spread (max - min) / median; the machine (CPU model, cores, OpenCL device), the load average before and
after, the date and the commit are recorded with it.
"""
from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
# 11 repeats: with 5, the median of a second run falls inside the first run's min-max with probability
# 0.83 per figure even when every repeat is an independent draw of one distribution (0.97 with 9, 0.988 with
# 11), so 5 repeats cannot show that ~60 figures reproduce (docs/benchmarks.md, reproducibility).
DEFAULT_REPEATS = 11
# Speed-ups, formed per repeat: (name, numerator key, denominator key), so that > 1 means the measured
# path is faster than its baseline (rates: measured / baseline; times: baseline / measured).
RATIOS = (
    ("segments_opencl_vs_numpy", "segment_points_per_s_opencl", "segment_points_per_s_numpy"),
    ("tau_full_cortex_opencl_grid_vs_numpy", "tau_full_cortex_s_numpy_baseline", "tau_full_cortex_s_opencl_grid"),
    ("tau_full_cortex_opencl_exact_vs_direct", "tau_full_cortex_s_opencl_exact_direct",
     "tau_full_cortex_s_opencl_exact"),
    # issue 14: the OpenCL R2 map against a SciPy least_squares loop, scaled from its vertex sample
    ("r2_sigmoid_opencl_vs_scipy", "r2_sigmoid_scipy_full_cortex_s", "r2_sigmoid_full_cortex_s"),
)


def is_timing(key):
    """Whether a benchmark key is a measured figure (a time, a rate, a memory peak) rather than a property
    of the benchmark case (sizes, counts, path values), which is listed once."""
    return (key.endswith(("_s", "_ms", "_mb")) or "_per_s" in key or "_s_" in key or "_fraction_of_bound" in key
            or "_cost_" in key)


def summarise(values):
    """median, min, max, q1, q3, rel_spread of a list of numbers (and the values themselves)."""
    v = sorted(float(x) for x in values)
    q1, _, q3 = statistics.quantiles(v, n=4, method="inclusive") if len(v) > 1 else (v[0], v[0], v[0])
    med = statistics.median(v)
    return {"median": med, "min": v[0], "max": v[-1], "q1": q1, "q3": q3,
            "rel_spread": (v[-1] - v[0]) / med if med else 0.0, "runs": [float(x) for x in values]}


def reproduced(earlier, later):
    """Which medians of one `make bench` result (`later`, the JSON of --out) fall inside the min-max of
    another (`earlier`): {"inside": [keys], "outside": [(key, later median, earlier min, earlier max)]},
    over the figures and ratios both hold (figures of the benchmark case are not timings and are skipped)."""
    a = {**earlier["figures"], **earlier["ratios"]}
    b = {**later["figures"], **later["ratios"]}
    out = {"inside": [], "outside": []}
    for k in sorted(a.keys() & b.keys()):
        m = b[k]["median"]
        if a[k]["min"] <= m <= a[k]["max"]:
            out["inside"].append(k)
        else:
            out["outside"].append((k, m, a[k]["min"], a[k]["max"]))
    return out


def machine():
    """CPU model, cores, OpenCL device, OS, versions, commit."""
    from . import stats as _stats

    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), cpu)
    except OSError:
        pass
    try:
        b = _stats.run_benchmark([(1024, 8)], repeats=1).to_dict()
        device = b["opencl_device"] or "none"
    except Exception as e:  # the figures still mean something without the name
        device = f"unknown ({e})"
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True, timeout=10).stdout.strip() or "unknown"
    except OSError:
        commit = "unknown"
    return {"cpu": cpu, "cores": os.cpu_count(), "opencl_device": device, "os": platform.platform(),
            "python": platform.python_version(), "numpy": np.__version__, "commit": commit,
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


def run_suite(repeats=DEFAULT_REPEATS, parts=("field", "map", "plan"), field_seconds=0.5, map_cpu=True, progress=None):
    """The benchmark figures over `repeats` interleaved repeats (see the module doc). Returns a dict
    {"machine", "repeats", "load_average_before", "load_average_after", "figures": {key: summary},
    "ratios": {name: summary}, "seconds"}."""
    from . import bench, bench_map, bench_plan
    from . import field as _field
    from . import mapping as _mapping

    if repeats < 1:
        raise ValueError(f"repeats {repeats}: expected at least 1")
    unknown = set(parts) - {"field", "map", "plan"}
    if unknown:
        raise ValueError(f"unknown benchmark part(s) {', '.join(sorted(unknown))}; expected field, map, plan")
    t0 = time.perf_counter()
    load_before = os.getloadavg()
    runs, ratios = {}, {name: [] for name, _, _ in RATIOS}
    cortex, head, coil = (str(ROOT / p) for p in ("meshes/cortex_327684.vtp", "meshes/fsaverage_head.vtp",
                                                 "coils/MagStim-70.json"))
    baseline_inputs = bench_map.baseline_inputs(cortex, head, coil) if "map" in parts else None
    for r in range(repeats):
        figures = {}
        if "field" in parts:
            figures.update(dict(_field.benchmark(seconds=field_seconds)))
            figures.update(bench.field_baseline(min_seconds=field_seconds))
        if "map" in parts:
            figures.update(dict(_mapping.benchmark(cortex, head, coil, cpu=map_cpu)))
            figures.update(bench_map.time_baseline(*baseline_inputs))
            figures.update(bench_map.scipy_baseline(cortex, head, coil))
            if "r2_sigmoid_scipy_per_vertex_ms" in figures and "n_vertices" in figures:
                figures["r2_sigmoid_scipy_full_cortex_s"] = (figures["r2_sigmoid_scipy_per_vertex_ms"] * 1e-3
                                                             * figures["n_vertices"])
        if "plan" in parts:
            figures.update({k: v for k, v in bench_plan.measure().items() if isinstance(v, (int, float))})
        for k, v in figures.items():
            runs.setdefault(k, []).append(v)
        for name, num, den in RATIOS:
            if num in figures and den in figures and figures[den]:
                ratios[name].append(figures[num] / figures[den])
        if progress:
            progress(r + 1, repeats)
    return {"machine": machine(), "repeats": repeats, "parts": list(parts), "load_average_before": load_before,
            "load_average_after": os.getloadavg(),
            "figures": {k: summarise(v) for k, v in sorted(runs.items()) if is_timing(k)},
            "case": {k: v[-1] for k, v in sorted(runs.items()) if not is_timing(k)},
            "ratios": {k: summarise(v) for k, v in ratios.items() if v},
            "seconds": time.perf_counter() - t0}


def markdown(result, command):
    """The tables of docs/benchmarks.md's generated section from a run_suite result."""
    m = result["machine"]
    la, lb = result["load_average_before"], result["load_average_after"]
    lines = [f"Generated by `{command}` on {m['date']}, commit {m['commit']}: {result['repeats']} repeats, "
             f"{result['seconds']:.0f} s in all.",
             "",
             f"Machine: {m['cpu']}, {m['cores']} cores; OpenCL device: {m['opencl_device']}; {m['os']}; "
             f"Python {m['python']}, NumPy {m['numpy']}. Load average (1, 5, 15 min) {la[0]:.1f}, {la[1]:.1f}, "
             f"{la[2]:.1f} before and {lb[0]:.1f}, {lb[1]:.1f}, {lb[2]:.1f} after.",
             "",
             "| ratio (per repeat, baseline in the same repeat) | median | min – max | spread |",
             "|---|---|---|---|"]
    for k, s in result["ratios"].items():
        lines.append(f"| `{k}` | **{s['median']:.3g}×** | {s['min']:.3g} – {s['max']:.3g} | "
                     f"{100 * s['rel_spread']:.0f} % |")
    lines += ["", "| figure | median | min – max | IQR | spread |", "|---|---|---|---|---|"]
    for k, s in result["figures"].items():
        lines.append(f"| `{k}` | {s['median']:.4g} | {s['min']:.4g} – {s['max']:.4g} | {s['q1']:.4g} – "
                     f"{s['q3']:.4g} | {100 * s['rel_spread']:.0f} % |")
    lines += ["", "Spread = (max − min) / median over the repeats of this run. Units: `_s` seconds, `_ms` "
              "milliseconds, `_per_s` per second, `_mb` MB.", "",
              "Benchmark case: " + ", ".join(f"`{k}` = {v:g}" for k, v in result["case"].items()) + "."]
    if "previous" in result:
        lines += ["", *previous_run_markdown(result["previous"])]
    return "\n".join(lines)


def previous_run(earlier, later):
    """How `later` (a run_suite result) reproduces `earlier`: {"commit", "date", "cpu", "same_cpu", "inside",
    "outside"}, where inside and outside are those of reproduced(earlier, later) (figures whose median in
    `later` falls inside or outside `earlier`'s min-max) and outside's entries gain the relative distance of
    the median from the nearer end of that range."""
    r = reproduced(earlier, later)
    m = earlier.get("machine", {})
    outside = []
    for k, med, lo, hi in r["outside"]:
        end = hi if med > hi else lo
        outside.append((k, med, lo, hi, med / end - 1 if end else None))
    return {"commit": m.get("commit", "unknown"), "date": m.get("date", "unknown"), "cpu": m.get("cpu", "unknown"),
            "same_cpu": m.get("cpu") == later.get("machine", {}).get("cpu"), "inside": r["inside"],
            "outside": outside}


def previous_run_markdown(p):
    """The generated section's paragraph and table on how this run reproduces the previous one."""
    n = len(p["inside"]) + len(p["outside"])
    lines = [f"**Against the previous run** (commit {p['commit']}, {p['date']}"
             + ("" if p["same_cpu"] else f", another CPU: {p['cpu']}") + f"): {len(p['inside'])} of {n} medians "
             "of this run lie inside the previous run's min – max."]
    if p["outside"]:
        lines += ["", "| outside the previous run's min – max | this run's median | previous min – max | "
                  "distance from the range |", "|---|---|---|---|"]
        lines += [f"| `{k}` | {med:.4g} | {lo:.4g} – {hi:.4g} | " + (f"{100 * d:+.1f} %" if d is not None else "–")
                  + " |" for k, med, lo, hi, d in p["outside"]]
    return lines


def main(argv):
    import argparse
    import sys

    p = argparse.ArgumentParser(prog="python -m corticomap.bench all", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=DEFAULT_REPEATS)
    p.add_argument("--parts", default="field,map,plan", help="comma list of field, map, plan")
    p.add_argument("--json", action="store_true", help="print the result as JSON (else the markdown tables)")
    p.add_argument("--out", help="also write the JSON result here")
    p.add_argument("--doc", help="also replace the generated section of this markdown file (docs/benchmarks.md: "
                   "between <!-- bench:begin --> and <!-- bench:end -->)")
    p.add_argument("--no-cpu", action="store_true", help="skip the CPU reference in the mapping benchmark")
    p.add_argument("--previous", help="an earlier run's JSON (--out): report which medians of this run lie inside "
                   "its min - max (make bench: the previous out/bench/bench.json, kept as bench-previous.json)")
    a = p.parse_args(argv)
    earlier = None
    if a.previous:
        try:
            with open(a.previous, encoding="utf-8") as f:
                earlier = json.load(f)
            reproduced(earlier, earlier)  # checked before the run: a figure without min, median, max fails here
        except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
            print(f"python -m corticomap.bench all: --previous {a.previous}: {e!r}; expected the JSON of an earlier "
                  "--out, with 'figures' and 'ratios' of median, min and max", file=sys.stderr)
            return 2
    command = "python -m corticomap.bench all " + " ".join(argv)

    def progress(done, total):
        print(f"corticomap bench all: repeat {done}/{total}", file=sys.stderr, flush=True)

    result = run_suite(a.repeats, a.parts.split(","), map_cpu=not a.no_cpu, progress=progress)
    result["command"] = command.strip()
    if earlier is not None:
        result["previous"] = previous_run(earlier, result)
    text = json.dumps(result, indent=2)
    if a.out:
        tmp = f"{a.out}.tmp-{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text + "\n")
        os.replace(tmp, a.out)
    table = markdown(result, result["command"])
    if a.doc:
        replace_section(a.doc, table)
    print(text if a.json else table)
    return 0


BEGIN, END = "<!-- bench:begin -->", "<!-- bench:end -->"


def replace_section(path, table):
    """Replaces the text between BEGIN and END in `path` (both markers must be there), atomically."""
    with open(path, encoding="utf-8") as f:
        doc = f.read()
    i, j = doc.find(BEGIN), doc.find(END)
    if i < 0 or j < i:
        raise ValueError(f"{path}: expected the markers {BEGIN} and {END} around the generated section")
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(doc[:i + len(BEGIN)] + "\n" + table + "\n" + doc[j:])
    os.replace(tmp, path)
