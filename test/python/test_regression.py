"""Regression maps (corticomap.stats.regression, `map --stat r2-*`) against an independent
reference: SciPy's least_squares (trust-region reflective, bounded) from three fixed starts (for
sigmoid4 the kernel uses two of them, u0 = 0.5 and 0.25, and two computed ones: docs/mapping.md) and
with the same bounds, in the normalised coordinates of kernels/stats_regression.h, on a 2,000-vertex
sample of a simulated session on fsaverage5. Also the fitted x0 at the planted hotspot."""
from pathlib import Path

import numpy as np
import pytest

import corticomap

scipy_optimize = pytest.importorskip("scipy.optimize")

ROOT = Path(__file__).resolve().parents[2]
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"


def normalised(x, y):
    lo, hi = x.min(), x.max()
    m = y.mean()
    s = np.abs(y - m).max()
    return (x - lo) / (hi - lo), (y - m) / s


def scipy_r2(x, y, model):
    """Best R^2 over three fixed starts (sigmoid4 u0 = 0.5, 0.25, 0.75; exp c = 1, 4, 10), SciPy trf with the
    bounds of kernels/stats_regression.h."""
    u, t = normalised(x, y)
    syy = float((t * t).sum())
    if model == "sigmoid4":
        def f(p):
            return p[3] + (p[2] - p[3]) / (1 + np.exp(-p[1] * (u - p[0]))) - t

        def jac(p):
            d = u - p[0]
            s = 1 / (1 + np.exp(-p[1] * d))
            ds = (p[2] - p[3]) * s * (1 - s)
            return np.stack([-p[1] * ds, d * ds, s, 1 - s], 1)
        starts = [[u0, 10.0, t.max(), t.min()] for u0 in (0.5, 0.25, 0.75)]
        bounds = ([0, 0, -2, -2], [1, 100, 2, 2])
    else:  # exp: t = b0 + a exp(c u)
        def f(p):
            return p[2] + p[1] * np.exp(p[0] * u) - t

        def jac(p):
            e = np.exp(p[0] * u)
            return np.stack([p[1] * u * e, e, np.ones_like(u)], 1)
        starts = []
        for c in (1.0, 4.0, 10.0):
            a = (t.max() - t.min()) / (np.exp(c) - 1)
            starts.append([c, a, t.min() - a])
        bounds = ([0, 0, -2], [20, 4, 2])
    best = syy
    for p0 in starts:
        r = scipy_optimize.least_squares(f, np.clip(p0, bounds[0], bounds[1]), jac=jac, bounds=bounds, method="trf")
        best = min(best, 2 * r.cost)
    return 1 - best / syy


@pytest.fixture(scope="module")
def session():
    if not (CORTEX.exists() and HEAD.exists()):
        pytest.skip("sample anatomy missing: run `make build` (scripts/setup-anatomy.py)")
    v, f, n = corticomap.io.read_mesh(str(CORTEX))
    hv, hf, _ = corticomap.io.read_mesh(str(HEAD))
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    h = int(np.argmin(((v - np.array([-38.0, -22.0, 58.0])) ** 2).sum(1)))
    s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=100, seed=5)
    rng = np.random.default_rng(0)
    sample = np.sort(np.concatenate([[h], rng.choice(np.delete(np.arange(len(v)), h), 1999, replace=False)]))
    X = corticomap.mapping.field_matrix(v[sample], n[sample], s.poses, coil, field="exact")
    y = np.asarray(s.responses).ravel()
    ref = np.array([scipy_r2(x, y, "sigmoid4") for x in X])  # once for both devices
    return X, y, int(np.searchsorted(sample, h)), ref


def test_sigmoid_r2_at_every_vertex_within_1e3_of_scipy_or_higher(session):
    X, y, h, ref = session
    assert (corticomap.stats.regression(X, y, "sigmoid4", device="cpu").r2 - ref).min() >= -1e-3


@pytest.mark.parametrize("device", ["cpu", "opencl"])
def test_sigmoid_r2_matches_scipy_on_a_2000_vertex_sample(session, device):
    X, y, h, ref = session
    if device == "opencl":
        try:
            corticomap.stats.pearson(np.ones((1, 3)) * [1, 2, 3], np.array([1.0, 2.0, 4.0]), device="opencl")
        except ValueError:
            pytest.skip("no OpenCL device")
    r = corticomap.stats.regression(X, y, "sigmoid4", device=device)
    d = r.r2 - ref
    print(f"{device}: R^2 - SciPy: min {d.min():.2e}, max {d.max():.2e}, {np.sum(d > 1e-3)} vertices better by > 1e-3")
    assert np.all(np.isfinite(r.r2))
    # Measured: min -2.8e-4 on both devices (docs/mapping.md), better than SciPy by > 1e-3 at 135 vertices.
    assert d.min() >= -1e-3, f"vertex {int(np.argmin(d))}"
    assert int(np.argmax(r.r2)) == int(np.argmax(ref)) == h
    # The planted sigmoid's half-maximum field is the median field at the hotspot (simulate_mapping.h).
    x50 = float(np.median(X[h]))
    assert abs(r.parameters["x0"][h] - x50) <= 0.05 * x50


def test_exp_and_linear_r2_against_scipy_and_numpy(session):
    X, y, h, _ = session
    sub = X[::20]
    r = corticomap.stats.regression(sub, y, "exp", device="cpu")
    ref = np.array([scipy_r2(x, y, "exp") for x in sub])
    d = r.r2 - ref
    print(f"exp: R^2 - SciPy: min {d.min():.2e}, max {d.max():.2e}")
    assert d[ref >= 0.2].min() >= -1e-3
    assert d.min() >= -0.02  # measured -0.0063 (a noise vertex; -0.0098 with the kernel before session 4)
    lin = corticomap.stats.regression(X, y, "linear", device="cpu")
    rho = np.array([np.corrcoef(x, y)[0, 1] for x in X])
    np.testing.assert_allclose(lin.r2, rho ** 2, atol=1e-12)
    b, a = np.polyfit(X[h], y, 1)
    assert lin.parameters["slope"][h] == pytest.approx(b, rel=1e-9)
    assert lin.parameters["intercept"][h] == pytest.approx(a, rel=1e-9, abs=1e-12)
    d = lin.to_dict()
    assert d["model"] == "linear" and len(d["r2"]) == len(X) and set(d["parameters"]) == {"slope", "intercept"}


def test_bad_input_is_a_clear_error_and_constant_responses_a_zero_map(session):
    X, y, _, _ = session
    with pytest.raises(ValueError, match="at least 8 pulses, got 7"):
        corticomap.stats.regression(X[:, :7], y[:7], "sigmoid4")
    with pytest.raises(ValueError, match="unknown regression model"):
        corticomap.stats.regression(X, y, "logistic")
    with pytest.warns(RuntimeWarning, match="constant"):
        r = corticomap.stats.regression(X[:50], np.full(len(y), 0.3), "sigmoid4")
    assert np.all(r.r2 == 0) and all(np.all(p == 0) for p in r.parameters.values())
