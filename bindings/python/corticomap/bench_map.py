"""Mapping benchmark (python -m corticomap.bench map [--json]): the native figures of
`corticomap bench map` and, in the same process, the baseline: a vectorised NumPy O(n^2) Kendall
tau-b over the same precomputed field matrix (327,684 vertices x 34 pulses)."""
import argparse
import json
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]


def numpy_tau_b(X, y, chunk=32768):
    """tau-b per row of X (V, n) against y (n,): O(n^2) pair signs, vectorised over vertices,
    ties handled as in scipy.stats.kendalltau(variant='b')."""
    n = len(y)
    i, j = np.triu_indices(n, 1)
    sy = np.sign(y[j] - y[i])
    n0 = len(i)
    n2 = np.count_nonzero(sy == 0)
    out = np.empty(len(X))
    for s in range(0, len(X), chunk):
        x = X[s:s + chunk]
        sx = np.sign(x[:, j] - x[:, i])
        S = sx @ sy
        n1 = np.count_nonzero(sx == 0, axis=1)
        den = np.sqrt((n0 - n1) * float(n0 - n2))
        out[s:s + chunk] = np.divide(S, den, out=np.zeros_like(S, dtype=float), where=den > 0)
    return out


def scipy_sigmoid_fit(x, y):
    """R^2 of sigmoid4 by scipy.optimize.least_squares (trf, 2-point Jacobian, as a per-element loop
    like pyNIBS' regress_data would run it) from the three fixed starts of the SciPy reference in
    test/python/test_regression.py (kernels/stats_regression.h uses two of them and two computed ones)."""
    from scipy.optimize import least_squares
    lo, hi = x.min(), x.max()
    u = (x - lo) / (hi - lo)
    t = (y - y.mean()) / np.abs(y - y.mean()).max()
    best = float((t * t).sum())
    for u0 in (0.5, 0.25, 0.75):
        r = least_squares(lambda p: p[3] + (p[2] - p[3]) / (1 + np.exp(-p[1] * (u - p[0]))) - t,
                          [u0, 10.0, t.max(), t.min()], bounds=([0, 0, -2, -2], [1, 100, 2, 2]), method="trf")
        best = min(best, 2 * r.cost)
    return 1 - best / float((t * t).sum())


def baseline_inputs(cortex, head, coil_path):
    """(X, y) of the baseline: the grid field matrix (327,684 x 34) of the benchmark's simulated session
    and its responses; computed once, outside any timing."""
    import corticomap
    v, f, nrm = corticomap.io.read_mesh(cortex)
    hv, hf, _ = corticomap.io.read_mesh(head)
    coil = corticomap.Coil.load(coil_path)
    h = int(np.argmin(((v - np.array([-38.0, -22.0, 58.0])) ** 2).sum(1)))
    s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=34)
    X = corticomap.mapping.field_matrix(v, nrm, s.poses, coil, field="grid")
    return X, np.asarray(s.responses).ravel()


def time_baseline(X, y):
    """{"tau_full_cortex_s_numpy_baseline": seconds of numpy_tau_b(X, y)}."""
    t = time.perf_counter()
    numpy_tau_b(X, y)
    return {"tau_full_cortex_s_numpy_baseline": time.perf_counter() - t}


def scipy_baseline(cortex, head, coil_path):
    """{"r2_sigmoid_scipy_per_vertex_ms"}: scipy_sigmoid_fit over the 20 vertices nearest the hotspot of
    the native r2-sigmoid case's session (100 pulses); {} without SciPy."""
    try:
        import scipy  # noqa: F401
    except ImportError:
        return {}
    import corticomap
    v, f, nrm = corticomap.io.read_mesh(cortex)
    hv, hf, _ = corticomap.io.read_mesh(head)
    coil = corticomap.Coil.load(coil_path)
    h = int(np.argmin(((v - np.array([-38.0, -22.0, 58.0])) ** 2).sum(1)))
    s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=100)
    sample = np.argsort(((v - v[h]) ** 2).sum(1))[:20]
    X = corticomap.mapping.field_matrix(v[sample], nrm[sample], s.poses, coil, field="grid")
    y = np.asarray(s.responses).ravel()
    t = time.perf_counter()
    for x in X:
        scipy_sigmoid_fit(x, y)
    return {"r2_sigmoid_scipy_per_vertex_ms": (time.perf_counter() - t) / len(X) * 1e3}


def baseline(cortex, head, coil_path):
    result = time_baseline(*baseline_inputs(cortex, head, coil_path))
    result.update(scipy_baseline(cortex, head, coil_path))
    return result


def run(as_json, argv=()):
    p = argparse.ArgumentParser(prog="python -m corticomap.bench map")
    p.add_argument("--cortex", default=str(ROOT / "meshes" / "cortex_327684.vtp"))
    p.add_argument("--head", default=str(ROOT / "meshes" / "fsaverage_head.vtp"))
    p.add_argument("--coil", default=str(ROOT / "coils" / "MagStim-70.json"))
    p.add_argument("--baseline-only", action="store_true")
    p.add_argument("--no-cpu", action="store_true")
    a = p.parse_args(list(argv))
    result = baseline(a.cortex, a.head, a.coil)
    if not a.baseline_only:
        import corticomap
        result.update(corticomap.mapping.benchmark(a.cortex, a.head, a.coil, cpu=not a.no_cpu))
        if "tau_full_cortex_s_opencl_grid" in result:
            result["speedup_opencl_grid_vs_numpy"] = (result["tau_full_cortex_s_numpy_baseline"]
                                                      / result["tau_full_cortex_s_opencl_grid"])
        if "r2_sigmoid_full_cortex_s" in result and "r2_sigmoid_scipy_per_vertex_ms" in result:
            scipy_full = result["r2_sigmoid_scipy_per_vertex_ms"] * 1e-3 * result["n_vertices"]
            result["speedup_r2_sigmoid_vs_scipy"] = scipy_full / result["r2_sigmoid_full_cortex_s"]
    print(json.dumps(result) if as_json else "\n".join(f"{k:36s} {v:14.4g}" for k, v in sorted(result.items())))
    return 0
