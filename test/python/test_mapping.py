"""Mapping end to end: localisation on real anatomy (fsaverage5 cortex + fsaverage head, built by
`make build` from the nilearn and mne packages), Python/CLI parity, and bad input through the CLI."""
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import corticomap
from cli_support import corticomap_cli

ROOT = Path(__file__).resolve().parents[2]
MESHES = ROOT / "meshes"
CORTEX = MESHES / "fsaverage5_pial_lh.vtp"
HEAD = MESHES / "fsaverage_head.vtp"
# Five planted hotspots around the left hand knob (fsaverage surface RAS, mm): the knob itself
# (MNI-like -38, -22, 58) and four points about 7 mm from it on the precentral crown.
HAND_KNOB = [(-38, -22, 58), (-32, -18, 62), (-44, -26, 54), (-36, -28, 60), (-42, -16, 56)]


def cli():
    return corticomap_cli("map")


@pytest.fixture(scope="module")
def anatomy():
    if not (CORTEX.exists() and HEAD.exists()):
        pytest.skip("sample anatomy missing: run `make build` (scripts/setup-anatomy.py)")
    v, f, n = corticomap.io.read_mesh(str(CORTEX))
    hv, hf, _ = corticomap.io.read_mesh(str(HEAD))
    return v, f, hv, hf


def localisation_errors(anatomy, coil_name, stats=("kendall", "cog"), seed=3):
    v, f, hv, hf = anatomy
    coil = corticomap.Coil.load(str(ROOT / "coils" / f"{coil_name}.json"))
    errors = {s: [] for s in stats}
    for p in HAND_KNOB:
        h = int(np.argmin(((v - np.array(p)) ** 2).sum(1)))
        s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=40, seed=seed)
        r = corticomap.map(v, f, s.poses, s.responses, coil, stat=list(stats))
        for hs in r.hotspots:
            errors[hs.stat].append(float(np.linalg.norm(v[hs.vertex] - v[h])))
    return errors


def test_tau_localises_five_hand_knob_hotspots_with_a_figure_of_eight(anatomy):
    e = localisation_errors(anatomy, "MagStim-70")
    print("MagStim-70 tau errors (mm):", np.round(e["kendall"], 2), "CoG errors (mm):", np.round(e["cog"], 2))
    assert max(e["kendall"]) <= 5.0


def test_tau_with_the_circular_coil_and_how_far_cog_lands(anatomy):
    e = localisation_errors(anatomy, "MCF-75")
    print("MCF-75 tau errors (mm):", np.round(e["kendall"], 2), "CoG errors (mm):", np.round(e["cog"], 2))
    assert max(e["kendall"]) <= 8.0
    # [Matthaeus2008] found CoG fails to localise: here it lands several mm off for every hotspot.
    assert min(e["cog"]) > max(e["kendall"])


def test_python_and_cli_give_the_same_maps(anatomy, tmp_path):
    v, f, hv, hf = anatomy
    stim, out, summary = tmp_path / "stim.csv", tmp_path / "map.vtp", tmp_path / "s.json"
    subprocess.run([cli(), "simulate", "mapping", "--cortex", str(CORTEX), "--scalp", str(HEAD), "--coil",
                    str(ROOT / "coils" / "MagStim-70.json"), "--hotspot-vertex", "2565", "--n", "30", "--seed", "5",
                    "--out", str(stim)], check=True, capture_output=True)
    subprocess.run([cli(), "map", "--cortex", str(CORTEX), "--stimuli", str(stim), "--coil",
                    str(ROOT / "coils" / "MagStim-70.json"), "--stat", "kendall,pearson", "--device", "cpu",
                    "--out", str(out), "--summary", str(summary)], check=True, capture_output=True)
    arrays = corticomap.io.read_vtp_arrays(str(out))
    d = corticomap.mapping.read_stimuli(str(stim))
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    r = corticomap.map(v, f, d.poses, d.responses, coil, stat=["kendall", "pearson"], muscles=d.muscles,
                       didt=d.didt, device="cpu")
    for name in ("APB_kendall", "APB_pearson"):
        np.testing.assert_allclose(arrays[name], r.maps[name], atol=1e-12)
    s = json.loads(summary.read_text())
    assert s["maps"][0]["hotspot_vertex"] == r.hotspots[0].vertex
    assert set(s["maps"][0]) >= {"muscle", "stat", "hotspot_vertex", "hotspot_mm", "value", "n_max_regions"}


# ---- bad input through the CLI: exit 2, a message naming the problem, no output file ----------

HEADER = "pos_x,pos_y,pos_z,x_x,x_y,x_z,y_x,y_y,y_z,z_x,z_y,z_z,didt,APB\n"


def tiny_session(tmp_path, rows):
    """A flat square cortex under a ring coil, and stimulation rows given as strings."""
    cortex = tmp_path / "cortex.vtp"
    x, y = np.meshgrid(np.linspace(-20, 20, 9), np.linspace(-20, 20, 9))
    verts = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 20.0)])
    faces = []
    for i in range(8):
        for j in range(8):
            a = i * 9 + j
            faces += [[a, a + 1, a + 9], [a + 1, a + 10, a + 9]]
    corticomap.io.write_vtp(str(cortex), verts, np.array(faces, dtype=np.int32), {})
    stim = tmp_path / "stim.csv"
    stim.write_text(HEADER + "".join(rows))
    return cortex, stim


def good_row(dx, resp):
    return f"{dx},0,0,1,0,0,0,1,0,0,0,1,1e6,{resp}\n"


def run_map(tmp_path, cortex, stim, *extra):
    out = tmp_path / "out.vtp"
    p = subprocess.run([cli(), "map", "--cortex", str(cortex), "--stimuli", str(stim), "--coil",
                        str(ROOT / "coils" / "MCF-75.json"), "--out", str(out), *extra], capture_output=True, text=True)
    return p, out


def test_non_orthonormal_axes_name_the_row(tmp_path):
    rows = [good_row(i, 0.1 * i + 0.1) for i in range(4)]
    rows[2] = "2,0,0,1,0,0,0,1.01,0,0,0,1,1e6,0.3\n"
    cortex, stim = tiny_session(tmp_path, rows)
    p, out = run_map(tmp_path, cortex, stim)
    assert p.returncode == 2 and "pulse 3" in p.stderr and "orthonormal" in p.stderr, p.stderr
    assert not out.exists()


def test_nan_response_names_the_row(tmp_path):
    rows = [good_row(i, 0.1 * i + 0.1) for i in range(4)]
    rows[1] = good_row(1, "nan")
    cortex, stim = tiny_session(tmp_path, rows)
    p, out = run_map(tmp_path, cortex, stim)
    assert p.returncode == 2 and "pulse 2" in p.stderr and "APB" in p.stderr, p.stderr
    assert not out.exists()


def test_fewer_than_three_pulses(tmp_path):
    cortex, stim = tiny_session(tmp_path, [good_row(0, 1), good_row(1, 2)])
    p, out = run_map(tmp_path, cortex, stim)
    assert p.returncode == 2 and "at least 3 pulses" in p.stderr
    assert not out.exists()


def test_constant_responses_give_zeros_and_a_warning(tmp_path):
    cortex, stim = tiny_session(tmp_path, [good_row(i, 1.0) for i in range(5)])
    p, out = run_map(tmp_path, cortex, stim)
    assert p.returncode == 0 and "constant" in p.stderr
    assert np.all(corticomap.io.read_vtp_arrays(str(out))["APB_kendall"] == 0)


def test_mesh_without_faces_and_nan_coordinates(tmp_path):
    _, stim = tiny_session(tmp_path, [good_row(i, i) for i in range(4)])
    nofaces = tmp_path / "points.ply"
    nofaces.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n0 0 20\n1 0 20\n0 1 20\n")
    p, out = run_map(tmp_path, nofaces, stim)
    assert p.returncode == 2 and "face" in p.stderr.lower(), p.stderr
    assert not out.exists()
    nan = tmp_path / "nan.ply"
    nan.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 20\nnan 0 20\n0 1 20\n3 0 1 2\n")
    p, out = run_map(tmp_path, nan, stim)
    assert p.returncode == 2 and ("finite" in p.stderr or "NaN" in p.stderr or "nan" in p.stderr), p.stderr
    assert not out.exists()


def test_map_on_a_regular_grid_writes_nifti(tmp_path):
    _, stim = tiny_session(tmp_path, [good_row(3 * i - 6, 0.2 * i + (i % 2) * 0.05) for i in range(6)])
    out = tmp_path / "map.nii.gz"
    p = subprocess.run([cli(), "map", "--grid", "-20,20,-20,20,10,30,5", "--stimuli", str(stim), "--coil",
                        str(ROOT / "coils" / "MCF-75.json"), "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    import nibabel
    img = nibabel.load(str(out))
    assert img.shape == (9, 9, 5)
    np.testing.assert_allclose(img.affine[:3, 3], [-20, -20, 10])
    np.testing.assert_allclose(np.diag(img.affine)[:3], [5, 5, 5])


# ---- artificial zero measurements ([Matthaeus2008] 4.5.3.1-2) and threshold CoG (Eq. 4.18) ---------------

def test_artificial_zeros_in_python_and_the_cli_summary(tmp_path):
    cortex, stim = tiny_session(tmp_path, [good_row(3 * i - 6, 0.2 * i + (i % 2) * 0.05) for i in range(6)])
    summary = tmp_path / "s.json"
    p, out = run_map(tmp_path, cortex, stim, "--artificial-zeros", "17", "--artificial-radius", "40",
                     "--summary", str(summary), "--device", "cpu")
    assert p.returncode == 0, p.stderr
    s = json.loads(summary.read_text())
    assert s["artificial_zeros"]["count"] == 17 and s["artificial_zeros"]["value"] == 0
    assert s["artificial_zeros"]["radius_mm"] == 40 and s["n_pulses"] == 6 + 17
    d = corticomap.mapping.read_stimuli(str(stim))
    v, f, _ = corticomap.io.read_mesh(str(cortex))
    coil = corticomap.Coil.load(str(ROOT / "coils" / "MCF-75.json"))
    r = corticomap.map(v, f, d.poses, d.responses, coil, device="cpu", didt=d.didt, muscles=d.muscles,
                       artificial_zeros=17, artificial_radius=40)
    np.testing.assert_allclose(corticomap.io.read_vtp_arrays(str(out))["APB_kendall"], r.maps["APB_kendall"],
                               atol=1e-12)
    np.testing.assert_allclose(r.artificial_zeros.poses[:, :3, 3], s["artificial_zeros"]["positions_mm"],
                               atol=1e-9)
    plain = corticomap.map(v, f, d.poses, d.responses, coil, device="cpu", didt=d.didt, muscles=d.muscles)
    assert len(plain.artificial_zeros.poses) == 0
    assert not np.allclose(plain.maps["APB_kendall"], r.maps["APB_kendall"])
    t = corticomap.map(v, f, d.poses, 60 + 10 * d.responses, coil, device="cpu", response_kind="threshold",
                       artificial_zeros=5)
    assert t.artificial_zeros.value == 111


def test_threshold_cog_map_ignores_non_responders(tmp_path):
    # responders at x = -10, -5, 0 with 50, 60, 70 %; two non-responders (111) at x = 5, 10:
    # Eq. 4.18 puts the CoG at x = (20 (-10) + 10 (-5)) / 30 = -8.33 (nearest vertex x = -10); with
    # y_max = 111 over all sites it would be at (61 (-10) + 51 (-5)) / 153 = -5.65 (vertex x = -5).
    ys = [50, 60, 70, 111, 111]
    cortex, stim = tiny_session(tmp_path, [good_row(5 * i - 10, y) for i, y in enumerate(ys)])
    summary = tmp_path / "s.json"
    p, _ = run_map(tmp_path, cortex, stim, "--stat", "cog", "--response-kind", "threshold", "--summary", str(summary))
    assert p.returncode == 0, p.stderr
    s = json.loads(summary.read_text())
    assert s["no_response_value"] == 111
    np.testing.assert_allclose(s["maps"][0]["hotspot_mm"], [-10, 0, 20], atol=1e-12)
