"""The adaptive next site (corticomap next-site / corticomap.mapping.next_site): the ranking against an
independent NumPy brute force of the criterion (fields from corticomap.efield, every leading pair and old
pulse), CLI/Python parity on a `plan grid` candidate file, bad input, and a small closed loop in which the
adaptive choice is not worse than random sampling (scripts/adaptive_mapping_study.py)."""
import importlib.util
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import corticomap
from cli_support import corticomap_cli

ROOT = Path(__file__).resolve().parents[2]
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"
COIL = ROOT / "coils" / "MagStim-70.json"
KNOB = np.array([-38.0, -22.0, 58.0])


@pytest.fixture(scope="module")
def anatomy():
    if not all(p.exists() for p in (CORTEX, HEAD)):
        pytest.skip("sample anatomy missing: run `make build` (scripts/setup-anatomy.py)")
    (v, f, _), (hv, hf, _) = (corticomap.io.read_mesh(str(p)) for p in (CORTEX, HEAD))
    coil = corticomap.Coil.load(str(COIL))
    h = int(np.argmin(((v - KNOB) ** 2).sum(1)))
    s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=8, seed=5)
    head = corticomap.headsurface.HeadSurface.load(str(HEAD))
    grid = corticomap.planning.grid(head, KNOB, yaw=45.0, spacing=(8.0, 8.0), extent=(2, 2, 2, 2))
    return dict(v=v, f=f, coil=coil, s=s, grid=grid, h=h)


def brute_concordance(old, cand):
    """C(p) from its definition: mean over leading pairs a < b of (1/n) sum_i sgn(dx_a) sgn(dx_b)."""
    K, n = old.shape
    out = np.zeros(cand.shape[1])
    for p in range(cand.shape[1]):
        s = np.sign(cand[:, p : p + 1] - old)  # K x n
        total, pairs = 0.0, 0
        for a in range(K):
            for b in range(a + 1, K):
                total += np.dot(s[a], s[b]) / n
                pairs += 1
        out[p] = total / pairs
    return out


def magnitudes(coil, points, poses):
    return np.array([np.linalg.norm(corticomap.efield(coil, points, T, device="cpu"), axis=1) for T in poses]).T


def test_ranking_matches_a_numpy_brute_force(anatomy):
    a = anatomy
    cand = np.array([t["pose"] for t in a["grid"].to_dict()["targets"]])
    r = corticomap.mapping.next_site(a["v"], a["f"], a["s"].poses, a["s"].responses, a["coil"], cand, count=6,
                                     leading=12, device="cpu")
    # The leading vertices: the 12 best of the map of the same pulses and every vertex tied with the 12th
    # (best first, ties by index; a tie beyond 256 in all is thinned evenly).
    tau = corticomap.map(a["v"], a["f"], a["s"].poses, a["s"].responses, a["coil"], device="cpu").maps
    tau = next(iter(tau.values()))
    order = np.lexsort((np.arange(len(tau)), -tau))
    better, tied = int((tau > tau[order[11]]).sum()), int((tau >= tau[order[11]]).sum())
    if tied <= 256:
        lead = order[:tied]
    else:
        need, group = 256 - better, tied - better
        lead = np.concatenate([order[:better], order[better + np.arange(need) * group // need]])
    np.testing.assert_array_equal(r.leading_vertices, lead)
    print(f"leading: {len(lead)} ({better} above the 12th's value, {tied} at or above it)")
    assert r.hotspot.vertex == lead[0]
    # The criterion from fields computed independently (corticomap.efield at the leading vertices).
    pts = a["v"][lead]
    expected = brute_concordance(magnitudes(a["coil"], pts, a["s"].poses), magnitudes(a["coil"], pts, cand))
    np.testing.assert_allclose(r.concordance, expected, atol=1e-12)
    order = np.lexsort((np.arange(len(expected)), expected))[:6]
    assert [s.candidate for s in r.ranked] == list(order)
    assert [s.rank for s in r.ranked] == [1, 2, 3, 4, 5, 6]
    np.testing.assert_allclose(r.ranked[0].pose, cand[order[0]])
    # The criterion is not constant here (the test could not tell a ranking from an index order otherwise).
    assert expected.max() - expected.min() > 0.1
    d = r.to_dict()
    assert d["ranked"][0]["candidate"] == order[0] and d["leading"]["source"] == "top"
    assert d["hotspot"]["hotspot_vertex"] == r.hotspot.vertex


def test_cli_and_python_agree_on_a_plan_grid_file(anatomy, tmp_path):
    a = anatomy
    stim = tmp_path / "so_far.csv"
    corticomap.mapping.write_stimuli(str(stim), a["s"].poses, a["s"].responses, ["APB"])
    grid = tmp_path / "grid.json"
    grid.write_text(json.dumps(a["grid"].to_dict()))
    out = tmp_path / "ranked.json"
    p = subprocess.run([corticomap_cli("next-site"), "next-site", "--cortex", str(CORTEX), "--coil", str(COIL),
                        "--stimuli", str(stim), "--candidates", str(grid), str(grid), "--count", "3", "--device",
                        "cpu", "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    cli = json.loads(out.read_text())
    cand = corticomap.mapping.read_candidates([str(grid), str(grid)])
    assert cand.shape == (2 * len(a["grid"].to_dict()["targets"]), 4, 4)
    py = corticomap.mapping.next_site(a["v"], a["f"], a["s"].poses, a["s"].responses, a["coil"], cand, count=3,
                                      device="cpu").to_dict()
    n = len(cand) // 2
    assert cli["ranked"][0]["file"] == str(grid) and py["ranked"][0]["file"] == ""
    assert [s["index"] for s in cli["ranked"]] == [s["candidate"] % n for s in cli["ranked"]]
    for d in (cli, py):
        for s in d["ranked"]:
            s.pop("file"), s.pop("index")
    assert cli.keys() == py.keys()
    assert cli["ranked"] == py["ranked"] and cli["leading"] == py["leading"]
    np.testing.assert_allclose(cli["concordance"], py["concordance"], atol=1e-12)
    # The same grid twice: equal scores, the earlier copy ranks first.
    assert cli["ranked"][1]["candidate"] == cli["ranked"][0]["candidate"] + n
    np.testing.assert_allclose(cli["concordance"][:n], cli["concordance"][n:], atol=0)


def test_bad_input_is_a_value_error(anatomy):
    a = anatomy
    cand = np.array([t["pose"] for t in a["grid"].to_dict()["targets"]])
    args = (a["v"], a["f"], a["s"].poses, a["s"].responses, a["coil"])
    with pytest.raises(ValueError, match="count"):
        corticomap.mapping.next_site(*args, cand, count=0)
    with pytest.raises(ValueError, match="no candidate poses"):
        corticomap.mapping.next_site(*args, np.zeros((0, 4, 4)))
    bad = cand.copy()
    bad[2, 0, 3] = np.nan
    with pytest.raises(ValueError, match=r"candidates\[2\]"):
        corticomap.mapping.next_site(*args, bad)
    with pytest.raises(ValueError, match="muscle"):
        corticomap.mapping.next_site(*args, cand, muscle="FDI")
    with pytest.raises(ValueError, match="3 pulses|at least 3"):
        corticomap.mapping.next_site(a["v"], a["f"], a["s"].poses[:2], a["s"].responses[:2], a["coil"], cand)


def load_study():
    spec = importlib.util.spec_from_file_location("adaptive_mapping_study",
                                                  ROOT / "scripts" / "adaptive_mapping_study.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def test_small_closed_loop_adaptive_is_not_worse_than_random(anatomy):
    study = load_study().study(n_subjects=4, budget=30, seed=2, progress=False)
    errors = {s: np.array([r["errors"][s] for r in study["subjects"]]) for s in ("adaptive", "random")}
    print({s: np.round(e.mean(0), 1) for s, e in errors.items()})
    # Mean error over the subjects and every pulse count (the area under the error curves).
    assert errors["adaptive"].mean() <= errors["random"].mean()
    med = study["summary"]
    assert med["adaptive"]["median"] <= med["random"]["median"]
