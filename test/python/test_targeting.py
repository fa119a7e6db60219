"""End-to-end targeting accuracy (corticomap.targeting, `corticomap simulate targeting`; issue 12 item 6)
against closed-form distributions: with every noise source off but the robot's, the coil-centre error
is the norm of an isotropic Gaussian (Maxwell: quantiles sigma * sqrt(chi2_3 quantile)) and the
orientation error |N(0, sigma)| (half-normal); with no noise at all the chain is exact. On the synthetic
head of test_registration (fresh clone, no meshes/); the CLI's JSON equals Python's to_dict()."""
import json
import subprocess

import numpy as np
import pytest
from scipy.stats import chi2, halfnorm

import corticomap.targeting as tg
from cli_support import corticomap_cli
from test_registration import synthetic_head

LANDMARKS = (("C3", 45.0), ("Cz", 0.0), ("C4", -45.0))
QUIET = {"calibration_noise": (0, 0, 0), "digitization_noise": (0, 0), "head_jitter": (0, 0)}


@pytest.fixture(scope="module")
def head():
    v, f, fid = synthetic_head()
    return v, f, fid, (0.8 * v, f)  # the cortex: the head shrunk by 0.8 (~ 15-20 mm deep)


def pooled(r, key):
    return np.concatenate([getattr(m, key) for m in r.landmarks])


def test_noiseless_chain_is_exact(head):
    v, f, fid, cortex = head
    r = tg.simulate_targeting((v, f), fid, cortex, trials=3, landmarks=LANDMARKS, robot_noise=(0, 0), **QUIET)
    assert pooled(r, "centre_error_mm").max() < 0.01
    assert pooled(r, "orientation_error_deg").max() < 0.01
    assert pooled(r, "field_shift_mm").max() == 0


def test_robot_noise_alone_gives_the_closed_form_distributions(head):
    v, f, fid, cortex = head
    s_mm, s_deg = 0.5, 0.3
    r = tg.simulate_targeting((v, f), fid, cortex, trials=120, landmarks=LANDMARKS, robot_noise=(s_mm, 0), **QUIET)
    c = pooled(r, "centre_error_mm")  # 360 samples of |N(0, s^2 I_3)|
    assert np.median(c) == pytest.approx(s_mm * np.sqrt(chi2.ppf(0.5, 3)), rel=0.08)
    assert np.percentile(c, 95) == pytest.approx(s_mm * np.sqrt(chi2.ppf(0.95, 3)), rel=0.12)
    assert pooled(r, "orientation_error_deg").max() < 0.01
    r = tg.simulate_targeting((v, f), fid, cortex, trials=120, landmarks=LANDMARKS, robot_noise=(0, s_deg), **QUIET)
    g = pooled(r, "orientation_error_deg")
    assert np.median(g) == pytest.approx(halfnorm.ppf(0.5, scale=s_deg), rel=0.1)
    # a rotation about the flange origin moves the coil centre (the tool offset) but never the angle's law
    assert r.landmarks[0].to_dict()["orientation_error_deg"]["median"] == pytest.approx(
        np.median(r.landmarks[0].orientation_error_deg))


def test_cli_equals_python_seeded_and_bad_input(head, tmp_path):
    v, f, fid, cortex = head
    import corticomap.io as cio

    cio.write_vtp(str(tmp_path / "head.vtp"), v, f, {})
    cio.write_vtp(str(tmp_path / "cortex.vtp"), *cortex, {})
    base = {k: list(map(float, fid[k])) for k in ("nasion", "lpa", "rpa")}
    ten20 = {k: list(map(float, p)) for k, p in fid.items() if k not in base}
    (tmp_path / "fid.json").write_text(json.dumps({**base, "landmarks_10_20": ten20}))
    args = ["simulate", "targeting", "--head", str(tmp_path / "head.vtp"), "--fiducials", str(tmp_path / "fid.json"),
            "--cortex", str(tmp_path / "cortex.vtp"), "--trials", "2", "--seed", "3", "--landmarks", "C3:45,Cz:0"]
    out = tmp_path / "r.json"
    p = subprocess.run([corticomap_cli(), *args, "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "| C3 |" in p.stdout and "| Cz |" in p.stdout
    py = tg.simulate_targeting(str(tmp_path / "head.vtp"), str(tmp_path / "fid.json"), str(tmp_path / "cortex.vtp"),
                               trials=2, seed=3, landmarks=tg.parse_landmarks("C3:45,Cz:0"))
    assert json.loads(out.read_text()) == json.loads(json.dumps(py.to_dict()))  # same seed, same numbers
    assert py.table() in p.stdout
    for bad, what in ((["--trials", "0"], "trials"), (["--landmarks", "T7:0"], "T7"),
                      (["--head-jitter", "nan,1"], "head"), (["--robot-noise=-1,0"], "robot_noise")):
        o = tmp_path / "bad.json"
        q = subprocess.run([corticomap_cli(), *args, *bad, "--out", str(o)], capture_output=True, text=True)
        assert q.returncode == 2, (bad, q.stderr)
        assert what in q.stderr and not o.exists()
    (tmp_path / "nofid.json").write_text(json.dumps({"lpa": base["lpa"], "rpa": base["rpa"]}))
    bad = [*args[:5], str(tmp_path / "nofid.json"), *args[6:]]
    q = subprocess.run([corticomap_cli(), *bad], capture_output=True, text=True)
    assert q.returncode == 2 and "nasion" in q.stderr and "nofid.json" in q.stderr, q.stderr
