"""Measured field grids as coils (`coil import-measured`, lib/coil/measured_grid.h): a grid of E
"measured" from a known coil (its exact E at the nodes, at a stated dI/dt, rows shuffled) read back
equals that coil sampled on the same grid (`coil convert`), gives that coil's map on the sample
anatomy, and malformed grids exit 2."""
import subprocess

import numpy as np
import pytest

import corticomap
from cli_support import ROOT, corticomap_cli
from test_mapping import CORTEX, HEAD, anatomy  # noqa: F401  (the anatomy fixture)

BOX = "-100,100,-100,100,0,100"
DIDT = 1.4e8  # A/s: a measurement at 140 A/us


def grid_nodes(h=5.0):
    x = np.arange(-100, 100 + 1e-9, h)
    y = np.arange(-100, 100 + 1e-9, h)
    z = np.arange(0, 100 + 1e-9, h)
    return np.stack(np.meshgrid(x, y, z, indexing="ij"), axis=-1).reshape(-1, 3)


def measured_csv(path, coil, didt=DIDT, seed=0):
    P = grid_nodes()
    E = corticomap.efield(coil, P, didt=didt, device="cpu")
    rows = np.c_[P, E][np.random.default_rng(seed).permutation(len(P))]
    np.savetxt(path, rows, delimiter=",", header="x,y,z,Ex,Ey,Ez", comments="", fmt="%.10g")


def coil_cmd(*args):
    return subprocess.run([corticomap_cli("coil"), "coil", *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def coils(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("measured")
    exact = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    measured_csv(tmp / "grid.csv", exact)
    r = coil_cmd("import-measured", "--grid", str(tmp / "grid.csv"), "--didt", str(DIDT),
                 "--out", str(tmp / "m.nii.gz"))
    assert r.returncode == 0, r.stderr
    r = coil_cmd("convert", str(ROOT / "coils" / "MagStim-70.json"), str(tmp / "s.nii.gz"), "--grid-spacing", "5",
                 "--grid-box", BOX)
    assert r.returncode == 0, r.stderr
    return exact, corticomap.Coil.load(str(tmp / "m.nii.gz")), corticomap.Coil.load(str(tmp / "s.nii.gz")), tmp


def test_measured_grid_equals_the_coil_sampled_on_that_grid(coils):
    exact, measured, sampled, _ = coils
    rng = np.random.default_rng(1)
    P = np.column_stack([rng.uniform(-90, 90, 3000), rng.uniform(-90, 90, 3000), rng.uniform(5, 95, 3000)])
    Em = corticomap.efield(measured, P, didt=1e6, device="cpu")
    Es = corticomap.efield(sampled, P, didt=1e6, device="cpu")
    assert np.abs(Em - Es).max() <= 1e-6 * np.abs(Es).max()  # CSV with 10 digits, float32 storage
    # And near the exact field where a 5 mm grid can follow it (>= 20 mm from the windings).
    deep = P[P[:, 2] >= 20]
    E0 = corticomap.efield(exact, deep, device="cpu")
    Ed = corticomap.efield(measured, deep, device="cpu")
    n = np.linalg.norm(E0, axis=1)
    assert (np.linalg.norm(Ed - E0, axis=1) / np.maximum(n, 0.01 * n.max())).max() <= 0.02
    # The Python reader is the CLI's.
    py = corticomap.coil.import_measured(str(coils[3] / "grid.csv"), DIDT)
    assert np.array_equal(corticomap.efield(py, P[:50], device="cpu"), Em[:50])


def test_measured_grid_gives_the_coils_map(anatomy, coils):  # noqa: F811
    exact, measured, sampled, _ = coils
    v, f, hv, hf = anatomy
    h = int(np.argmin(((v - np.array([-38, -22, 58])) ** 2).sum(1)))
    s = corticomap.mapping.simulate(v, f, hv, hf, exact, h, n=40, seed=5)
    maps = {name: corticomap.map(v, f, s.poses, s.responses, c, stat="kendall", device="cpu")
            for name, c in [("exact", exact), ("measured", measured), ("sampled", sampled)]}
    hot = {k: m.hotspots[0].vertex for k, m in maps.items()}
    assert hot["measured"] == hot["sampled"]
    assert np.linalg.norm(v[hot["measured"]] - v[hot["exact"]]) <= 3.0, hot
    assert np.linalg.norm(v[hot["measured"]] - v[h]) <= 5.0


@pytest.mark.parametrize("case", ["irregular", "repeated", "missing_column", "didt_zero"])
def test_malformed_measured_grids_exit_2(tmp_path, case):
    P = grid_nodes()[:: 1]
    P = P[(np.abs(P[:, 0]) <= 10) & (np.abs(P[:, 1]) <= 10) & (P[:, 2] <= 10)]
    rows = np.c_[P, np.ones((len(P), 3))]
    header, didt, expected = "x,y,z,Ex,Ey,Ez", "1e6", {"irregular": "off the grid", "repeated": "twice",
                                                     "missing_column": "Ez", "didt_zero": "dI/dt"}[case]
    if case == "irregular":
        rows[3, 0] += 1.3
    elif case == "repeated":
        rows = np.r_[rows, rows[:1]]
        rows = np.delete(rows, 5, axis=0)
    elif case == "missing_column":
        rows, header = rows[:, :5], "x,y,z,Ex,Ey"
    elif case == "didt_zero":
        didt = "0"
    np.savetxt(tmp_path / "g.csv", rows, delimiter=",", header=header, comments="", fmt="%.10g")
    r = coil_cmd("import-measured", "--grid", str(tmp_path / "g.csv"), "--didt", didt,
                 "--out", str(tmp_path / "c.nii.gz"))
    assert r.returncode == 2 and expected in r.stderr, r.stderr
    assert not (tmp_path / "c.nii.gz").exists()
