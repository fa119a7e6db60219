"""corticomap.stats against SciPy/NumPy and brute-force NumPy versions of [Matthaeus2008]'s formulas
(Eqs 4.2-4.15), written independently here. CPU path (double): 1e-12; OpenCL (float): 1e-5 on
float-representable data without exact ties."""
import warnings

import numpy as np
import pytest
import scipy.stats

import corticomap.stats as st


def opencl_available():
    try:
        st.pearson(np.ones((1, 3)) * [1, 2, 3], np.array([1.0, 2.0, 4.0]), device="opencl")
        return True
    except ValueError:
        return False


needs_opencl = pytest.mark.skipif(not opencl_available(), reason="no OpenCL device")


def field(rng, n_vertices, n, levels=0):
    if levels:
        return rng.integers(0, levels, size=(n_vertices, n)).astype(float)
    return rng.uniform(0.1, 2.0, size=(n_vertices, n)).astype(np.float32).astype(float)


def responses(rng, x, levels=0):
    y = np.exp(2 * x) + rng.normal(0, 0.5, size=x.shape)
    return np.round(y * levels) / levels if levels else y


def scipy_tau(X, y):
    return np.array([scipy.stats.kendalltau(x, y, variant="b").statistic for x in X])


@pytest.mark.parametrize("n", [3, 4, 5, 10, 34, 39, 40, 100, 333, 1000])
@pytest.mark.parametrize("ties", [False, True])
def test_kendall_cpu_equals_scipy(n, ties):
    rng = np.random.default_rng(n + 1000 * ties)
    X = field(rng, 12, n, levels=4 if ties else 0)
    y = responses(rng, X[0], levels=2 if ties else 0)
    ref = scipy_tau(X, y)
    ref = np.where(np.isnan(ref), 0.0, ref)  # scipy gives NaN for a constant row; we map 0
    for method in ["auto", "pairs", "merge"]:
        got = st.kendall_tau_b(X, y, device="cpu", method=method)
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)


@needs_opencl
@pytest.mark.parametrize("n", [3, 34, 200, 1000, 1500])
def test_kendall_opencl_equals_scipy(n):
    rng = np.random.default_rng(n)
    X = field(rng, 40, n)  # float32 values, ties only by coincidence
    y = responses(rng, X[3])
    ref = scipy_tau(X, y)
    for method in ["auto", "pairs", "merge"]:
        np.testing.assert_allclose(st.kendall_tau_b(X, y, device="opencl", method=method), ref, rtol=0, atol=1e-5)


@needs_opencl
@pytest.mark.parametrize("n", [100, 1000, 1024, 1025])
def test_kendall_opencl_with_ties_equals_scipy(n):
    """All OpenCL kernels count ties exactly: the pair kernel (n <= 1024), the lane sort (n <= 1024) and
    the per-vertex merge (n > 1024), with ties in x, in y (a quarter of the pulses at the smallest
    response) and in both, negative and signed-zero field values, and 45 vertices (a partial work-item).
    The counts are integers; only the final division is float."""
    rng = np.random.default_rng(n + 7)
    X = field(rng, 45, n, levels=6) - 2.0  # -2 .. 3
    X[1, : n // 2] = np.where(rng.random(n // 2) < 0.5, -0.0, 0.0)  # -0 ties +0
    y = responses(rng, X[3], levels=2)
    y[rng.choice(n, n // 4, replace=False)] = y.min()
    ref = scipy_tau(X, y)
    for device, method in [("cpu", "merge"), ("cpu", "pairs"), ("opencl", "pairs"), ("opencl", "merge")]:
        got = st.kendall_tau_b(X, y, device=device, method=method)
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 if device == "cpu" else 1e-6, err_msg=device + method)


def test_kendall_threshold_maps_absolute_value():
    rng = np.random.default_rng(3)
    X = field(rng, 20, 30)
    y = 100 - 20 * X[5] + rng.normal(0, 1, 30)  # thresholds fall as the field grows
    signed = st.kendall_tau_b(X, y, device="cpu")
    assert signed[5] < -0.8
    np.testing.assert_array_equal(st.kendall_tau_b(X, y, device="cpu", response_kind="threshold"), np.abs(signed))


@pytest.mark.parametrize("device", ["cpu", pytest.param("opencl", marks=needs_opencl)])
def test_pearson_equals_numpy(device):
    rng = np.random.default_rng(4)
    for n in [3, 34, 500]:
        X = field(rng, 30, n)
        y = responses(rng, X[0]) + 50
        ref = np.array([np.corrcoef(x, y)[0, 1] for x in X])
        tol = 1e-12 if device == "cpu" else 1e-5
        np.testing.assert_allclose(st.pearson(X, y, device=device), ref, rtol=0, atol=tol)
        np.testing.assert_allclose(st.pearson(X, y, device=device, response_kind="threshold"), np.abs(ref),
                                   rtol=0, atol=tol)


def brute_ratio(x, y):
    """Eq. 4.14 as printed, Gaussian windows sigma = 10 (max - min) / n (section 4.5.3)."""
    n = len(x)
    sigma = 10 * (x.max() - x.min()) / n
    g = np.exp(-0.5 * ((x[:, None] - x[None, :]) / sigma) ** 2) / (sigma * np.sqrt(2 * np.pi))  # g[i, j] = g_j(x_i)
    m = (g @ y) / g.sum(axis=1)
    return 1 - (np.sum(y ** 2) - np.sum(m ** 2)) / (np.sum(y ** 2) - np.sum(y) ** 2 / n)


@pytest.mark.parametrize("device", ["cpu", pytest.param("opencl", marks=needs_opencl)])
def test_correlation_ratio_equals_brute_force(device):
    rng = np.random.default_rng(5)
    for n in [3, 12, 34, 200]:
        X = field(rng, 25, n)
        y = responses(rng, X[1]) + 2.0
        ref = np.array([brute_ratio(x, y) for x in X])
        np.testing.assert_allclose(st.correlation_ratio(X, y, device=device), ref, rtol=0,
                                   atol=1e-11 if device == "cpu" else 1e-5)


def brute_nmi(x, y):
    """Eqs 4.5-4.8 with numpy.histogram2d over equal-width bins, numpy's 'sturges' count."""
    k = len(np.histogram_bin_edges(x, bins="sturges")) - 1
    assert k == st.sturges_bins(len(x))
    pxy, _, _ = np.histogram2d(x, y, bins=k)
    pxy = pxy / len(x)

    def h(p):
        p = p[p > 0]
        return -np.sum(p * np.log(p))

    hx, hy, hxy = h(pxy.sum(axis=1)), h(pxy.sum(axis=0)), h(pxy.ravel())
    return (hx + hy - hxy) / min(hx, hy)


def near_bin_edge(x, tol=1e-5):
    k = st.sturges_bins(len(x))
    t = (x - x.min()) / (x.max() - x.min()) * k
    inner = (x != x.min()) & (x != x.max())
    return np.any(np.abs(t - np.round(t))[inner] < tol * k)


@pytest.mark.parametrize("device", ["cpu", pytest.param("opencl", marks=needs_opencl)])
def test_nmi_equals_brute_force(device):
    rng = np.random.default_rng(6)
    for n in [3, 10, 34, 300]:
        X = field(rng, 25, n)
        y = responses(rng, X[2])
        ref = np.array([brute_nmi(x, y) for x in X])
        got = st.nmi(X, y, device=device)
        if device == "cpu":
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)
        else:  # float and double may bin a value at an edge differently
            keep = np.array([not near_bin_edge(x) for x in X])
            assert keep.sum() > len(X) // 2
            np.testing.assert_allclose(got[keep], ref[keep], rtol=0, atol=1e-5)


def test_centre_of_gravity_equals_brute_force():
    rng = np.random.default_rng(7)
    verts = rng.uniform(-60, 60, size=(300, 3))
    coils = rng.uniform(-60, 60, size=(25, 3)) + [0, 0, 90]
    y = rng.uniform(0, 3, 25)
    for kind, w in [("amplitude", y), ("threshold", y.max() - y)]:
        p = (w[:, None] * coils).sum(axis=0) / w.sum()
        d = np.linalg.norm(verts - p, axis=1)
        ref = (d - d.min()) / (d.max() - d.min())
        np.testing.assert_allclose(st.centre_of_gravity(verts, coils, y, response_kind=kind), ref, rtol=0, atol=1e-12)
        np.testing.assert_allclose(st.centre_of_gravity_point(coils, y, response_kind=kind), p, rtol=0, atol=1e-12)


def test_threshold_centre_of_gravity_eq_4_18_by_hand():
    # responders 50, 60, 70 % -> y_max = 70, weights 20, 10, 0; the sites coded 111 and 120 are
    # non-responders (>= no_response_value, default 111) and carry no weight.
    coils = np.array([[0, 0, 0], [10, 0, 0], [0, 20, 0], [100, 100, 0], [-50, 0, 0]], float)
    y = np.array([50, 60, 70, 111, 120], float)
    np.testing.assert_allclose(st.centre_of_gravity_point(coils, y, response_kind="threshold"), [10 / 3, 0, 0],
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(st.centre_of_gravity_point(coils, y, response_kind="threshold",
                                                          no_response_value=65), [0, 0, 0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("device", ["cpu", pytest.param("opencl", marks=needs_opencl)])
def test_constant_responses_give_zeros_and_a_warning(device):
    X = field(np.random.default_rng(8), 10, 20)
    for f in [st.kendall_tau_b, st.pearson, st.correlation_ratio, st.nmi]:
        with pytest.warns(RuntimeWarning, match="constant"):
            out = f(X, np.full(20, 0.7), device=device)
        np.testing.assert_array_equal(out, np.zeros(10))
    with pytest.warns(RuntimeWarning, match="constant"):
        np.testing.assert_array_equal(st.centre_of_gravity(X[:, :3], X[:, 3:6], np.ones(10)), np.zeros(10))


@pytest.mark.parametrize("device", ["cpu", pytest.param("opencl", marks=needs_opencl)])
def test_constant_field_at_a_vertex_gives_zero(device):
    rng = np.random.default_rng(9)
    X = field(rng, 10, 20)
    X[4] = 1.5
    y = responses(rng, X[0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for f in [st.kendall_tau_b, st.pearson, st.correlation_ratio, st.nmi]:
            out = f(X, y, device=device)
            assert out[4] == 0.0 and np.all(np.isfinite(out))


def test_bad_input_is_value_error():
    X = np.ones((4, 5)) * np.arange(5)
    with pytest.raises(ValueError, match="3 pulses"):
        st.kendall_tau_b(X[:, :2], np.array([1.0, 2.0]), device="cpu")
    with pytest.raises(ValueError, match="pulse 2"):
        st.pearson(X, np.array([1.0, 2.0, np.nan, 3.0, 4.0]), device="cpu")
    with pytest.raises(ValueError, match="responses"):
        st.nmi(X, np.arange(4.0), device="cpu")
    with pytest.raises(ValueError, match="device"):
        st.pearson(X, np.arange(5.0), device="gpu")
    with pytest.raises(ValueError, match="response kind"):
        st.pearson(X, np.arange(5.0), device="cpu", response_kind="mep")
    with pytest.raises(ValueError, match="negative amplitude"):
        st.centre_of_gravity(np.zeros((2, 3)), np.eye(3), np.array([1.0, -1.0, 2.0]))
