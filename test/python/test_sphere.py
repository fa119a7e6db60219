"""The spherical head model through Python and the CLI: a direct NumPy implementation of the
Heller & van Hulsteyn (1992) closed form for dipoles as the reference, the local scalp fit against
scipy's least squares, and bad input (exit 2 / ValueError)."""
import subprocess

import numpy as np
import pytest
from scipy.optimize import least_squares

import corticomap
from cli_support import corticomap_cli

CENTRE = np.array([2.0, -3.0, 82.0])  # coil frame = world frame (identity pose); coil at z <= 0
RADIUS = 80.0


def hvh_efield(dipole_pos, dipole_moment, didt, points, centre):
    """Heller & van Hulsteyn 1992 in SI units, written from the paper (sphere centre at the origin):
    E(r) = -mu0/(4 pi) dI/dt / F^2 [F r x m - (m . grad F) r x r0], a = r0 - r,
    F = |a| (|r0| |a| + r0 . a), grad F = (|a|^2/|r0| + 2|a| + 2|r0| + r0.a/|a|) r0 - (|a| + 2|r0| + r0.a/|a|) r."""
    r = (points - centre) * 1e-3
    E = np.zeros_like(r)
    for r0, m in zip((dipole_pos - centre) * 1e-3, dipole_moment):
        a = r0 - r
        na = np.linalg.norm(a, axis=1)[:, None]
        nr0 = np.linalg.norm(r0)
        r0a = (a @ r0)[:, None]
        F = na * (nr0 * na + r0a)
        gradF = (na**2 / nr0 + 2 * na + 2 * nr0 + r0a / na) * r0 - (na + 2 * nr0 + r0a / na) * r
        mg = (gradF @ m)[:, None]
        E += -1e-7 * didt / F**2 * (F * np.cross(r, m) - mg * np.cross(r, r0))
    return E


def dipole_coil(n=80, seed=3):
    rng = np.random.default_rng(seed)
    pos = np.column_stack([rng.uniform(-60, 60, n), rng.uniform(-40, 40, n), rng.uniform(-8, -2, n)])
    mom = np.column_stack([rng.normal(0, 3e-6, n), rng.normal(0, 3e-6, n), rng.normal(2e-5, 1e-5, n)])
    return pos, mom, corticomap.Coil.from_elements(dipoles=np.column_stack([pos, mom]))


def inside_points(n=500, seed=4):
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(4 * n, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    u = u[u[:, 2] < -0.8][:n]  # under the coil
    return CENTRE + (RADIUS - rng.uniform(3, 60, len(u)))[:, None] * u


@pytest.mark.parametrize("device", ["cpu", "opencl"])
def test_dipoles_match_numpy_heller_van_hulsteyn(device):
    if device == "opencl" and not corticomap.field.opencl_available():
        pytest.skip("no OpenCL platform")
    pos, mom, coil = dipole_coil()
    P = inside_points()
    ref = hvh_efield(pos, mom, 1e6, P, CENTRE)
    E = corticomap.efield(coil, P, didt=1e6, device=device, head_model="sphere", sphere_centre=CENTRE,
                          sphere_radius=RADIUS)
    rel = np.linalg.norm(E - ref, axis=1) / np.linalg.norm(ref, axis=1)
    assert rel.max() <= (1e-6 if device == "cpu" else 1e-4), rel.max()
    air = corticomap.efield(coil, P, didt=1e6, device=device)
    assert np.linalg.norm(E - air, axis=1).max() > 0.05 * np.linalg.norm(air, axis=1).max()  # the model matters
    rhat = (P - CENTRE) / np.linalg.norm(P - CENTRE, axis=1)[:, None]
    radial = np.abs(np.sum(E * rhat, axis=1)) / np.linalg.norm(E, axis=1)
    assert radial.max() <= (1e-12 if device == "cpu" else 2e-6), radial.max()


def test_pose_moves_coil_and_sphere_together():
    pos, mom, coil = dipole_coil()
    P = inside_points(100)
    c, s = np.cos(0.4), np.sin(0.4)
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = [10, -5, 3]
    Pw = P @ T[:3, :3].T + T[:3, 3]
    Cw = T[:3, :3] @ CENTRE + T[:3, 3]
    E = corticomap.efield(coil, Pw, pose=T, device="cpu", head_model="sphere", sphere_centre=Cw, sphere_radius=RADIUS)
    ref = hvh_efield(pos, mom, 1e6, P, CENTRE) @ T[:3, :3].T
    assert np.abs(E - ref).max() <= 1e-9 * np.abs(ref).max()


def test_local_fit_matches_scipy_least_squares_sphere():
    rng = np.random.default_rng(5)
    u = rng.normal(size=(3000, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    u = u[u[:, 2] < 0]
    true_c, true_r = np.array([1.0, 2.0, 85.0]), 83.0
    scalp = true_c + (true_r + rng.normal(0, 0.8, len(u)))[:, None] * u
    _, _, coil = dipole_coil()
    P = inside_points(50)
    # The scalp vertices within 50 mm of the coil origin (the identity pose puts it at 0): scipy's fit.
    near = scalp[np.linalg.norm(scalp, axis=1) <= 50]
    fit = least_squares(lambda x: np.linalg.norm(near - x[:3], axis=1) - x[3], np.r_[near.mean(0) + [0, 0, 50], 50.0])
    E = corticomap.efield(coil, P, device="cpu", head_model="sphere", scalp=scalp)
    E_ref = corticomap.efield(coil, P, device="cpu", head_model="sphere", sphere_centre=fit.x[:3],
                              sphere_radius=fit.x[3])
    assert np.abs(E - E_ref).max() <= 1e-6 * np.abs(E_ref).max()


def run_cli(*args):
    return subprocess.run([corticomap_cli("field"), "field", *args], capture_output=True, text=True)


def test_cli_sphere_matches_python_and_refuses_bad_input(tmp_path):
    pos, mom, _ = dipole_coil(20)
    ccd = tmp_path / "d.ccd"
    rows = (" ".join(f"{v:.9g}" for v in np.r_[p * 1e-3, m]) for p, m in zip(pos, mom))
    ccd.write_text("# dipoles\n20\n" + "\n".join(rows) + "\n")
    P = inside_points(30)
    pts = tmp_path / "p.csv"
    np.savetxt(pts, P, delimiter=",", header="x,y,z", comments="")
    out = tmp_path / "e.csv"
    centre = ",".join(f"{v}" for v in CENTRE)
    r = run_cli("--coil", str(ccd), "--points", str(pts), "--device", "cpu", "--head-model", "sphere",
                "--sphere-centre", centre, "--sphere-radius", str(RADIUS), "--out", str(out))
    assert r.returncode == 0, r.stderr
    E = np.loadtxt(out, delimiter=",", skiprows=1)[:, 3:]
    ref = hvh_efield(pos, mom, 1e6, P, CENTRE)
    assert np.abs(E - ref).max() <= 1e-5 * np.abs(ref).max()  # CSV rounding
    bad = [
        (["--sphere-radius", "0"], "radius"),
        (["--sphere-radius", "-3"], "radius"),
        (["--sphere-radius", "30"], "outside the sphere"),
        (["--sphere-radius", "90"], "inside the sphere"),
    ]
    for extra, words in bad:
        args = ["--coil", str(ccd), "--points", str(pts), "--device", "cpu", "--head-model", "sphere",
                "--sphere-centre", centre, *extra, "--out", str(tmp_path / "x.csv")]
        r = run_cli(*args)
        assert r.returncode == 2 and words in r.stderr, (extra, r.stderr)
        assert not (tmp_path / "x.csv").exists()
    r = run_cli("--coil", str(ccd), "--points", str(pts), "--head-model", "sphere", "--sphere-centre", centre,
                "--sphere-radius", "80", "--field", "grid", "--out", str(tmp_path / "x.csv"))
    assert r.returncode == 2 and "--field exact" in r.stderr, r.stderr
    r = run_cli("--coil", str(ccd), "--points", str(pts), "--head-model", "sphere", "--out", str(tmp_path / "x.csv"))
    assert r.returncode == 2 and "scalp" in r.stderr, r.stderr
    with pytest.raises(ValueError, match="radius"):
        corticomap.efield(corticomap.Coil.load(str(ccd)), P, head_model="sphere", sphere_centre=CENTRE,
                          sphere_radius=-1.0)
