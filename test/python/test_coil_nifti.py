"""SimNIBS A-field coils (.nii.gz, lib/coil/coil_nifti.h): files written by nibabel in the layout
SimNIBS' ccd2nifti writes (shape (nx, ny, nz, 3), A per ampere in T*m/A, diagonal mm affine,
dIdtmax in the description) read back to scipy's trilinear interpolation (what SimNIBS'
coil_numpy uses), `coil convert x.json x.nii.gz` round trips within 0.5 % of the exact field and
is read by nibabel as SimNIBS reads it, and malformed files exit 2."""
import subprocess

import nibabel as nib
import numpy as np
import pytest
from scipy.ndimage import map_coordinates

import corticomap
from cli_support import ROOT, corticomap_cli


def dipole_A(pos_mm, mom, points_mm):
    """A per ampere (T*m/A) of magnetic dipoles, SI: 1e-7 m x r / |r|^3 (SimNIBS' _calculate_dadt_ccd)."""
    A = np.zeros_like(points_mm)
    for p, m in zip(pos_mm, mom):
        r = (points_mm - p) * 1e-3
        A += 1e-7 * np.cross(m, r) / np.linalg.norm(r, axis=1)[:, None] ** 3
    return A


def simnibs_file(path, origin=(-40.0, -30.0, 2.0), res=2.0, shape=(41, 31, 25), descrip="dIdtmax=147.5;coilname=test"):
    pos = np.array([[-10.0, 0, -5], [12, 3, -6]])
    mom = np.array([[0, 0, 3e-5], [1e-6, 0, -2e-5]])
    x, y, z = (origin[k] + res * np.arange(shape[k]) for k in range(3))
    nodes = np.stack(np.meshgrid(x, y, z, indexing="ij"), axis=-1).reshape(-1, 3)
    A = dipole_A(pos, mom, nodes).reshape(*shape, 3).astype(np.float32)
    affine = np.diag([res, res, res, 1.0])
    affine[:3, 3] = origin
    img = nib.Nifti1Image(A, affine)
    img.header["descrip"] = descrip
    img.to_filename(str(path))
    return img, pos, mom


def simnibs_interpolate(img, points):
    """SimNIBS' coil_numpy._get_field for the identity coil matrix: order-1 map_coordinates."""
    vox = (np.linalg.inv(img.affine) @ np.c_[points, np.ones(len(points))].T)[:3]
    data = np.asanyarray(img.dataobj)
    return np.stack([map_coordinates(data[..., k], vox, order=1) for k in range(3)], axis=1)


def test_nibabel_file_reads_back_to_simnibs_interpolation(tmp_path):
    img, pos, mom = simnibs_file(tmp_path / "c.nii.gz")
    coil = corticomap.Coil.load(str(tmp_path / "c.nii.gz"))
    rng = np.random.default_rng(1)
    P = np.column_stack([rng.uniform(-38, 38, 2000), rng.uniform(-28, 28, 2000), rng.uniform(4, 48, 2000)])
    ref = simnibs_interpolate(img, P)
    for device in ["cpu"] + (["opencl"] if corticomap.field.opencl_available() else []):
        A = corticomap.afield(coil, P, device=device)
        assert np.abs(A - ref).max() <= 1e-5 * np.abs(ref).max(), device
        E = corticomap.efield(coil, P, didt=1e6, device=device)
        assert np.abs(E + 1e6 * ref).max() <= 1e-5 * np.abs(1e6 * ref).max(), device
    # Against the exact A: within trilinear interpolation error (2 mm grid, >= 9 mm from the dipoles).
    exact = dipole_A(pos, mom, P)
    err = np.linalg.norm(ref - exact, axis=1) / np.maximum(np.linalg.norm(exact, axis=1), 0.01 * np.abs(exact).max())
    A = corticomap.afield(coil, P, device="cpu")
    err_ours = np.linalg.norm(A - exact, axis=1) / np.maximum(np.linalg.norm(exact, axis=1), 0.01 * np.abs(exact).max())
    assert err_ours.max() <= err.max() * 1.001 + 1e-6
    # Outside the grid: zero, as SimNIBS (map_coordinates' constant 0).
    assert np.all(corticomap.afield(coil, np.array([[0.0, 0.0, 80.0]]), device="cpu") == 0)
    info = subprocess.run([corticomap_cli("coil"), "coil", "info", str(tmp_path / "c.nii.gz"), "--json"],
                          capture_output=True, text=True)
    assert info.returncode == 0, info.stderr
    assert "147500000" in info.stdout.replace(".0", "") or "1.475e+08" in info.stdout, info.stdout


def test_convert_json_to_nifti_round_trip(tmp_path):
    out = tmp_path / "m70.nii.gz"
    r = subprocess.run([corticomap_cli("coil"), "coil", "convert", str(ROOT / "coils" / "MagStim-70.json"), str(out),
                        "--grid-box", "-100,100,-100,100,0,90"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    exact_coil = corticomap.Coil.load(str(ROOT / "coils" / "MagStim-70.json"))
    coil = corticomap.Coil.load(str(out))
    rng = np.random.default_rng(2)
    P = np.column_stack([rng.uniform(-60, 60, 3000), rng.uniform(-60, 60, 3000), rng.uniform(10, 80, 3000)])
    E0 = corticomap.efield(exact_coil, P, device="cpu")
    E = corticomap.efield(coil, P, device="cpu")
    n = np.linalg.norm(E0, axis=1)
    err = np.linalg.norm(E - E0, axis=1) / np.maximum(n, 0.01 * n.max())
    assert err.max() <= 5e-3, err.max()  # measured 3.6e-3 (docs/field-accuracy.md)
    # nibabel sees SimNIBS' layout: (nx, ny, nz, 3), the diagonal affine, A per ampere at the nodes.
    img = nib.load(str(out))
    assert img.shape == (135, 135, 61, 3)  # 200 mm / 1.5 rounded outwards
    expected = np.diag([1.5, 1.5, 1.5, 1]) + np.pad(np.array([[-100, -100, 0]]).T, ((0, 1), (3, 0)))
    assert np.allclose(img.affine, expected)
    nodes = np.array([[-100 + 1.5 * 70, -100 + 1.5 * 60, 1.5 * 8], [-100 + 1.5 * 20, -100 + 1.5 * 90, 1.5 * 30]])
    data = np.asanyarray(img.dataobj)
    A_nodes = np.array([data[70, 60, 8], data[20, 90, 30]])
    A_exact = corticomap.afield(exact_coil, nodes, device="cpu")
    assert np.abs(A_nodes - A_exact).max() <= 1e-6 * np.abs(A_exact).max()


def run_field(coil, tmp_path):
    pts = tmp_path / "p.csv"
    pts.write_text("x,y,z\n0,0,10\n")
    return subprocess.run([corticomap_cli("field"), "field", "--coil", str(coil), "--points", str(pts),
                           "--out", str(tmp_path / "o.csv")], capture_output=True, text=True)


@pytest.mark.parametrize("case", ["one_component", "singular_affine", "rotated_affine", "integer_data"])
def test_malformed_nifti_coils_exit_2(tmp_path, case):
    path = tmp_path / (f"{case}.nii" if case == "singular_affine" else f"{case}.nii.gz")
    data = np.zeros((4, 4, 4, 3), np.float32)
    affine = np.diag([2.0, 2.0, 2.0, 1.0])
    if case == "one_component":
        data = data[..., :1]
    elif case == "rotated_affine":
        c, s = np.cos(0.3), np.sin(0.3)
        affine[:2, :2] = 2 * np.array([[c, -s], [s, c]])
    elif case == "integer_data":
        data = data.astype(np.int16)
    img = nib.Nifti1Image(data, affine)
    img.header.set_sform(affine, code=1)
    img.to_filename(str(path))
    if case == "singular_affine":  # nibabel refuses to write one: zero srow_z (bytes 312-327) afterwards
        raw = bytearray(path.read_bytes())
        raw[312:328] = bytes(16)
        path.write_bytes(bytes(raw))
    r = run_field(path, tmp_path)
    expected = {"one_component": "three components", "singular_affine": "singular",
                "rotated_affine": "axis-aligned", "integer_data": "datatype"}[case]
    assert r.returncode == 2 and expected in r.stderr, r.stderr
    assert not (tmp_path / "o.csv").exists()
    with pytest.raises(ValueError, match=expected):
        corticomap.Coil.load(str(path))


def test_tcd_sampled_grid_element_equals_the_nifti(tmp_path):
    """.tcd type 3 (SimNIBS' SampledGridPointElements, ascii mode: data [nx][ny][nz][3], affine)."""
    import json

    img, _, _ = simnibs_file(tmp_path / "c.nii.gz", shape=(9, 7, 5))
    data = np.asanyarray(img.dataobj).astype(float)
    tcd = {"name": "grid", "stimulatorList": [{"name": "s", "maxdIdt": 1.5e8}],
           "coilElementList": [{"type": 3, "stimulator": 0, "data": data.tolist(), "affine": img.affine.tolist()}]}
    (tmp_path / "c.tcd").write_text(json.dumps(tcd))
    a = corticomap.Coil.load(str(tmp_path / "c.tcd"))
    b = corticomap.Coil.load(str(tmp_path / "c.nii.gz"))
    rng = np.random.default_rng(3)
    P = np.column_stack([rng.uniform(-40, -24, 200), rng.uniform(-30, -18, 200), rng.uniform(2, 10, 200)])
    assert np.array_equal(corticomap.afield(a, P, device="cpu"), corticomap.afield(b, P, device="cpu"))
    tcd["coilElementList"][0]["data"] = "eJwLAAA="  # SimNIBS' binary mode: a pickle, never loaded
    (tmp_path / "p.tcd").write_text(json.dumps(tcd))
    r = run_field(tmp_path / "p.tcd", tmp_path)
    assert r.returncode == 2 and "pickle" in r.stderr, r.stderr
