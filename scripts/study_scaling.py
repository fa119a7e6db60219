"""Speed-up of `study map` from 1 to 2 Dask workers on a simulated study (docs/scaling.md).

    .venv/bin/python scripts/study_scaling.py [--sessions 20] [--pulses 40] [--repeats 3] [--device auto]

Makes a study of N simulated sessions (fsaverage5 left pial cortex, fsaverage head, MagStim 70 mm
figure-of-eight, hotspots planted around the hand knob), then maps it with scheduler=serial, a
LocalCluster of 1 worker and one of 2 workers, interleaved, `repeats` times each (every run into a
fresh store, so nothing is cached). Prints one JSON object: per configuration the median and min-max of
the wall time (cluster start included and excluded), the speed-ups as ratios of medians, the machine's
load average before and after, and the maps' content hashes agreeing across configurations.
"""
import argparse
import json
import os
import statistics
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bindings", "python"))

from corticomap import coil as cm_coil  # noqa: E402
from corticomap import io, mapping, study, study_map  # noqa: E402


def _mesh(path):
    v, f, _ = io.read_mesh(path)
    return v, f


def make_sessions(folder, n, pulses):
    cortex = os.path.join(ROOT, "meshes", "fsaverage5_pial_lh.vtp")
    cv, cf = _mesh(cortex)
    sv, sf = _mesh(os.path.join(ROOT, "meshes", "fsaverage_head.vtp"))
    coil = cm_coil.load(os.path.join(ROOT, "coils", "MagStim-70.json"))
    files = []
    for k in range(n):
        r = mapping.simulate(cv, cf, sv, sf, coil, 4526 + 13 * k, n=pulses, seed=k + 1, noise=0.2)
        path = os.path.join(folder, f"session{k:02d}.csv")
        mapping.write_stimuli(path, r.poses, r.responses, r.muscles, r.didt)
        files.append(path)
    return cortex, files


def one_run(folder, cortex, files, scheduler, workers, device, tag):
    path = os.path.join(folder, f"{tag}-{time.monotonic_ns()}.db")
    with study.open_store(path, create=True) as s:
        s.add_subject("s")
        for k, f in enumerate(files):
            s.add_session("s", f"x{k:02d}", np.eye(4), stimulations=[f], cortex=cortex)
        t0 = time.perf_counter()
        r = study_map.map_study(s, os.path.join(ROOT, "coils", "MagStim-70.json"), scheduler=scheduler,
                                workers=workers, device=device)
        total = time.perf_counter() - t0
        hashes = sorted(s.load_map(i)[1]["sha256"] for i, _, _ in s.maps())
    return total, r["seconds"], hashes


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sessions", type=int, default=20)
    p.add_argument("--pulses", type=int, default=40)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--device", default="auto")
    a = p.parse_args()
    load_before = os.getloadavg()
    configs = [("serial", "serial", 1), ("local-1", "local", 1), ("local-2", "local", 2)]
    with tempfile.TemporaryDirectory() as folder:
        cortex, files = make_sessions(folder, a.sessions, a.pulses)
        times = {c[0]: [] for c in configs}
        hashes = {}
        for _ in range(a.repeats):
            for tag, scheduler, workers in configs:  # interleaved: a load change hits every configuration
                total, _, h = one_run(folder, cortex, files, scheduler, workers, a.device, tag)
                times[tag].append(total)
                hashes.setdefault(tag, h)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(json.dumps({
        "sessions": a.sessions, "pulses": a.pulses, "repeats": a.repeats, "device": a.device,
        "cpu_count": os.cpu_count(), "load_average_before": load_before, "load_average_after": os.getloadavg(),
        "wall_s": {k: {"median": med[k], "min": min(v), "max": max(v), "runs": v} for k, v in times.items()},
        "speedup_local2_vs_local1": med["local-1"] / med["local-2"],
        "speedup_local2_vs_serial": med["serial"] / med["local-2"],
        "maps_identical_across_configurations": len({tuple(h) for h in hashes.values()}) == 1,
        "command": "python scripts/study_scaling.py " + " ".join(sys.argv[1:]),
    }, indent=2))


if __name__ == "__main__":
    main()
