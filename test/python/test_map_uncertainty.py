"""Permutation FWE significance and the bootstrap hotspot region (`map --permutations/--bootstrap`,
corticomap.map(..., permutations=, bootstrap=)): calibration under the null, power with a planted
hotspot, coverage of the bootstrap region, the CLI summary and bad input.

CI time: the null-calibration test maps 200 sessions x 99 permutations (~200 vertices) and the
coverage test 50 sessions x 200 bootstrap resamples (~500 vertices); patches of fsaverage5 around
the hand knob, exact field, CPU: about 1-2 minutes each on the 2-core machine."""
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import corticomap
from cli_support import corticomap_cli

scipy_stats = pytest.importorskip("scipy.stats")

ROOT = Path(__file__).resolve().parents[2]
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"
KNOB = np.array([-38.0, -22.0, 58.0])


def patch(v, f, centre, radius):
    keep = np.linalg.norm(v - centre, axis=1) <= radius
    index = -np.ones(len(v), dtype=int)
    index[keep] = np.arange(keep.sum())
    faces = index[f]
    return v[keep], faces[(faces >= 0).all(1)]


@pytest.fixture(scope="module")
def anatomy():
    if not (CORTEX.exists() and HEAD.exists()):
        pytest.skip("sample anatomy missing: run `make build` (scripts/setup-anatomy.py)")
    v, f, _ = corticomap.io.read_mesh(str(CORTEX))
    hv, hf, _ = corticomap.io.read_mesh(str(HEAD))
    pv, pf = patch(v, f, KNOB, 20.0)
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    return pv, pf, hv, hf, coil


def test_fwe_is_calibrated_under_the_null_over_200_sessions(anatomy):
    pv, pf, hv, hf, coil = anatomy
    h = int(np.argmin(np.linalg.norm(pv - KNOB, axis=1)))
    s = corticomap.mapping.simulate(pv, pf, hv, hf, coil, h, n=30, seed=1)
    small = np.linalg.norm(pv - KNOB, axis=1) <= 12.0  # keep it affordable: ~200 vertices
    sv, sf = patch(pv, pf, KNOB, 12.0)
    assert 100 <= small.sum() <= 400
    rng = np.random.default_rng(7)
    hits = 0
    for k in range(200):
        y = rng.lognormal(0.0, 0.5, 30)  # independent of the field: the null
        # 99 permutations: p_FWE <= 0.05 exactly when at most 4 null maxima reach the value (level 5 %).
        r = corticomap.map(sv, sf, s.poses, y, coil, stat="kendall", field="exact", device="cpu",
                           permutations=99, seed=k + 1)
        hits += r.maps[r.hotspots[0].muscle + "_kendall_pfwe"].min() <= 0.05
    lo, hi = scipy_stats.binom.interval(0.95, 200, 0.05)
    print(f"null sessions with any vertex p_FWE <= 0.05: {hits}/200 (binomial 95 % interval {lo:.0f}..{hi:.0f})")
    assert lo <= hits <= hi


def test_planted_hotspot_is_significant_at_the_demo_settings(anatomy):
    pv, pf, hv, hf, coil = anatomy
    h = int(np.argmin(np.linalg.norm(pv - KNOB, axis=1)))
    s = corticomap.mapping.simulate(pv, pf, hv, hf, coil, h, n=40, seed=3)
    r = corticomap.map(pv, pf, s.poses, s.responses, coil, permutations=199)
    e = r.to_dict()["maps"][0]
    assert e["hotspot_vertex"] == h
    assert e["permutations"]["hotspot_p_fwe"] <= 0.05
    assert e["permutations"]["n"] == 199
    assert r.maps[e["muscle"] + "_kendall_pfwe"][h] == e["permutations"]["hotspot_p_fwe"]


def test_bootstrap_region_covers_the_planted_hotspot(anatomy):
    """The region (the most frequent replicate hotspots holding 95 % of the replicates) was designed on
    100 sessions of other seeds (1100-1199: 99/100); these test seeds gave 47/50 (docs/mapping.md)."""
    pv, pf, hv, hf, coil = anatomy
    near = np.where(np.linalg.norm(pv - KNOB, axis=1) <= 8.0)[0]
    covered, radii, areas = 0, [], []
    for k in range(50):
        h = int(near[k % len(near)])
        s = corticomap.mapping.simulate(pv, pf, hv, hf, coil, h, n=30, seed=100 + k, noise=0.6)
        r = corticomap.map(pv, pf, s.poses, s.responses, coil, field="exact", device="cpu", bootstrap=200,
                           seed=k + 1)
        e = r.to_dict()["maps"][0]
        covered += r.maps[e["muscle"] + "_kendall_region95"][h] == 1.0
        radii.append(e["bootstrap"]["radius_mm"])
        areas.append(e["bootstrap"]["area_mm2"])
    print(f"bootstrap 95 % region coverage: {covered}/50, median radius {np.median(radii):.1f} mm, "
          f"median area {np.median(areas):.0f} mm2")
    assert 45 <= covered <= 49


def test_cli_summary_and_bad_counts(anatomy, tmp_path):
    pv, pf, hv, hf, coil = anatomy
    h = int(np.argmin(np.linalg.norm(pv - KNOB, axis=1)))
    s = corticomap.mapping.simulate(pv, pf, hv, hf, coil, h, n=20, seed=2)
    corticomap.io.write_vtp(str(tmp_path / "patch.vtp"), pv, pf, {})
    corticomap.mapping.write_stimuli(str(tmp_path / "s.csv"), s.poses, s.responses, s.muscles)
    base = [corticomap_cli("map"), "map", "--cortex", str(tmp_path / "patch.vtp"), "--stimuli", str(tmp_path / "s.csv"),
            "--coil", str(ROOT / "coils" / "MagStim-70.json"), "--out", str(tmp_path / "m.vtp"),
            "--summary", str(tmp_path / "m.json")]
    subprocess.run(base + ["--permutations", "50", "--bootstrap", "20", "--seed", "4"], check=True,
                   capture_output=True)
    m = json.loads((tmp_path / "m.json").read_text())["maps"][0]
    py = corticomap.map(pv, pf, s.poses, s.responses, coil, muscles=s.muscles, permutations=50, bootstrap=20,
                        seed=4).to_dict()["maps"][0]
    assert set(m) == set(py)
    for key in ("permutations", "bootstrap", "metrics"):
        assert m[key].keys() == py[key].keys()
    assert m["permutations"]["hotspot_p_fwe"] == pytest.approx(py["permutations"]["hotspot_p_fwe"])
    for bad in (["--permutations", "-1"], ["--bootstrap", "0", "--permutations", "1000001"], ["--confidence", "1.5"]):
        p = subprocess.run(base + bad, capture_output=True, text=True)
        assert p.returncode == 2, bad
        assert "expected" in p.stderr
    with pytest.raises(ValueError, match="bootstrap: expected 0"):
        corticomap.map(pv, pf, s.poses, s.responses, coil, bootstrap=-5)


def test_joining_functions_refuse_bad_input_with_the_librarys_messages():
    v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    f = np.array([[0, 1, 2]])
    m = corticomap.mapping
    with pytest.raises(ValueError, match="null_maxima: expected at least one"):
        m.fwe_p_values([0.5], [])
    with pytest.raises(ValueError, match="null_maxima: expected ascending order"):
        m.fwe_threshold([2.0, 1.0])
    with pytest.raises(ValueError, match="alpha: expected a value in"):
        m.fwe_threshold([1.0, 2.0], alpha=1.0)
    with pytest.raises(ValueError, match="hotspot_vertex: 3 is outside the mesh"):
        m.hotspot_region(v, f, 3, [0])
    with pytest.raises(ValueError, match=r"bootstrap_hotspots\[1\]: vertex 7"):
        m.hotspot_region(v, f, 0, [0, 7])
    with pytest.raises(ValueError, match="bootstrap_hotspots: expected at least one"):
        m.hotspot_region(v, f, 0, [])
    with pytest.raises(ValueError, match="confidence: expected a value in"):
        m.hotspot_region(v, f, 0, [0], confidence=0.0)
    assert m.fwe_p_values([0.5, 3.0], [1.0, 2.0]) == pytest.approx([1.0, 1 / 3])
    assert list(m.hotspot_region(v, f, 0, [0, 0, 2], confidence=0.5).mask) == [1, 0, 0]
