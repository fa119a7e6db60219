"""Navigator frames from the T1 header (checked against nibabel's own reorientation), and
`corticomap session import|export` end to end: a Localite TriggerMarkers file and an EMG recording
written with MNE, a Brainsight export, exports read back exactly, and bad input (exit 2, the file and
element/line named, nothing written)."""

import json
import os
import subprocess

import numpy as np
import pytest

import corticomap
from corticomap import navigator
from cli_support import corticomap_cli

nib = pytest.importorskip("nibabel")

# One coil pose with axes known in each convention (see test/cpp/navigator/navigator_fixtures.h).
P_SIMNIBS = np.array([[1, 0, 0, -35.5], [0, -1, 0, -20.25], [0, 0, -1, 62], [0, 0, 0, 1]], float)
F_LOCALITE = np.array([[0, 0, 1, 0], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]], float)
F_BRAINSIGHT = np.diag([-1.0, 1, -1, 1])


def oblique_t1(tmp_path):
    """A T1 stored in L-S-A voxel order (not RAS), rotated 10 degrees, anisotropic voxels."""
    c, s = np.cos(np.radians(10)), np.sin(np.radians(10))
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    axes = np.array([[-1, 0, 0], [0, 0, 1], [0, 1, 0]], float).T  # voxel i -> -x, j -> +z, k -> +y
    aff = np.eye(4)
    aff[:3, :3] = rot @ axes @ np.diag([1.0, 1.2, 0.9])
    aff[:3, 3] = [90.0, -110.0, -70.0]
    img = nib.Nifti1Image(np.zeros((60, 70, 50), np.uint8), aff)
    img.set_qform(aff, code=1)
    img.set_sform(aff, code=1)
    path = tmp_path / "T1.nii.gz"
    nib.save(img, str(path))
    return path


def expected_frames(path):
    """^L T_W and ^B T_W from nibabel's RAS reorientation (as_closest_canonical), by the definitions."""
    ras = nib.as_closest_canonical(nib.load(str(path)))
    n = np.array(ras.shape[:3], float)
    p = np.array(ras.header.get_zooms()[:3], float)
    vox_from_world = np.linalg.inv(ras.affine)
    L = np.eye(4)
    L[:3, :3] = np.diag(p)
    L[:3, 3] = -p * np.array([n[0] / 2 - 1, n[1] / 2, n[2] / 2 - 1])
    B = np.eye(4)
    B[:3, :3] = np.diag([-p[0], -p[1], p[2]])
    B[:3, 3] = [p[0] * (n[0] - 1), p[1] * (n[1] - 1), 0]
    return L @ vox_from_world, B @ vox_from_world


def test_image_frames_from_the_nifti_header(tmp_path):
    t1 = oblique_t1(tmp_path)
    L, B = expected_frames(t1)
    np.testing.assert_allclose(navigator.localite_image_from_world(str(t1)), L, rtol=0, atol=1e-9)
    np.testing.assert_allclose(navigator.brainsight_from_world(str(t1)), B, rtol=0, atol=1e-9)
    # Spot check of the definition: the RAS image's voxel (0, 0, 0) is Localite (-(n/2-1) p, -(n/2) p, ...).
    ras = nib.as_closest_canonical(nib.load(str(t1)))
    corner = ras.affine @ [0, 0, 0, 1]
    p, n = np.array(ras.header.get_zooms()[:3]), np.array(ras.shape)
    np.testing.assert_allclose((L @ corner)[:3], -p * [n[0] / 2 - 1, n[1] / 2, n[2] / 2 - 1], atol=1e-9)
    np.testing.assert_allclose((B @ corner)[:3], [p[0] * (n[0] - 1), p[1] * (n[1] - 1), 0], atol=1e-9)


def matrix4d(T):
    return " ".join(f'data{r}{c}="{T[r, c]:+1.17f}"' for r in range(4) for c in range(4))


def trigger_xml(poses_localite, times_ms, space='coordinateSpace="RAS"', didt="83.0"):
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<TriggerMarkerList {space}>"]
    for T, t in zip(poses_localite, times_ms):
        lines += [
            f'    <TriggerMarker description="" recordingTime="{t:.0f}">',
            "        <ResponseValues>",
            f'            <Value key="valueA" response="{didt}"/>',
            '            <Value key="amplitudeA" response="55.0"/>',
            "        </ResponseValues>",
            f"        <Matrix4D {matrix4d(T)}/>",
            "    </TriggerMarker>",
        ]
    return "\n".join(lines + ["</TriggerMarkerList>", ""])


def test_localite_image_frame_and_brainsight_frame_poses(tmp_path):
    t1 = oblique_t1(tmp_path)
    L, B = expected_frames(t1)
    xml = tmp_path / "TriggerMarkers_Coil0_old.xml"
    xml.write_text(trigger_xml([L @ P_SIMNIBS @ F_LOCALITE] * 3, [0, 1000, 2000], space=""))
    with pytest.raises(ValueError, match="coordinateSpace"):
        navigator.read(str(xml))
    s = navigator.read(str(xml), localite_frame="image", t1=str(t1))
    assert s.frame == "image"
    np.testing.assert_allclose(s.poses[0], P_SIMNIBS, atol=1e-6)
    txt = tmp_path / "bs.txt"
    Tb = B @ P_SIMNIBS @ F_BRAINSIGHT
    row = "\t".join(f"{v:.17g}" for v in [*Tb[:3, 3], *Tb[:3, 0], *Tb[:3, 1], *Tb[:3, 2]])
    txt.write_text(
        "# Version: 13\n# Coordinate system: Brainsight\n# Encoding: UTF-8\n"
        "# Target Name\tLoc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\tm2n0\tm2n1\tm2n2\n"
        f"t1\t{row}\n"
    )
    s = navigator.read(str(txt), t1=str(t1))
    assert s.frame == "brainsight" and s.format == "brainsight-targets"
    np.testing.assert_allclose(s.poses[0], P_SIMNIBS, atol=1e-6)


# ---- session import / export through the CLI -------------------------------------------------


def cli():
    return corticomap_cli("session")


def session_files(tmp_path, n_markers=None):
    """TriggerMarkers (24 pulses, pulse 6 untracked) + an MNE FIF with 24 triggers (3 pre-activated)."""
    import test_emg as T

    x, onsets, amps, _ = T.synthetic()
    raw = T.raw_from(x, onsets)
    fif = tmp_path / "emg_raw.fif"
    raw.save(str(fif), verbose="ERROR", overwrite=True)
    rng = np.random.default_rng(2)
    poses = []
    for _ in range(len(onsets)):
        P = P_SIMNIBS.copy()
        P[:3, 3] += rng.uniform(-10, 10, 3)
        poses.append(P @ F_LOCALITE)
    poses[5] = np.eye(4)  # untracked
    k = len(onsets) if n_markers is None else n_markers
    xml = tmp_path / "TriggerMarkers_Coil0_20260101.xml"
    xml.write_text(trigger_xml(poses[:k], 12345 + onsets[:k] * 1000))
    return xml, fif, amps, poses


def test_session_import_localite_and_emg(tmp_path):
    xml, fif, amps, poses = session_files(tmp_path)
    out, qc = tmp_path / "stimuli.csv", tmp_path / "qc.csv"
    p = subprocess.run(
        [
            cli(),
            "session",
            "import",
            "--navigator",
            str(xml),
            "--emg",
            str(fif),
            "--notch-hz",
            "50",
            "--out",
            str(out),
            "--qc",
            str(qc),
        ],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["navigator"]["n_pulses"] == 24 and s["navigator"]["untracked_pulses"] == [6]
    assert s["n_records"] == 20 and s["pairing"].startswith("paired by time")
    assert sorted(d["pulse"] for d in s["not_mapped"]) == [4, 6, 11, 18]
    assert "pulse 6" in p.stderr and "untracked" in p.stderr
    d = corticomap.mapping.read_stimuli(str(out))
    kept = [i for i in range(24) if i not in (3, 5, 10, 17)]
    np.testing.assert_allclose(d.responses, amps[kept], rtol=0.01)
    np.testing.assert_allclose(d.poses, [poses[i] @ F_LOCALITE for i in kept], atol=1e-9)
    np.testing.assert_allclose(d.didt, 83e6)
    assert d.muscles == ["APB", "FDI"]
    assert len(qc.read_text().splitlines()) == 25


def test_session_import_mismatched_counts_and_bad_xml(tmp_path):
    xml, fif, _, _ = session_files(tmp_path, n_markers=23)
    out = tmp_path / "stimuli.csv"
    p = subprocess.run(
        [cli(), "session", "import", "--navigator", str(xml), "--emg", str(fif), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2
    assert "has 23 pulses" in p.stderr and "24 triggers" in p.stderr and str(fif) in p.stderr, p.stderr
    assert not out.exists()
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<?xml version="1.0"?>\n<TriggerMarkerList coordinateSpace="RAS">\n  <TriggerMarker>\n'
        '    <Matrix4D data00="1" data01="0"/>\n  </TriggerMarker>\n</TriggerMarkerList>\n'
    )
    p = subprocess.run(
        [cli(), "session", "import", "--navigator", str(bad), "--emg", str(fif), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and f"{bad}:4" in p.stderr and "data02" in p.stderr, p.stderr
    assert not out.exists()
    p = subprocess.run(
        [cli(), "session", "import", "--navigator", str(xml), "--out", str(xml)], capture_output=True, text=True
    )
    assert p.returncode == 2 and "refusing to overwrite" in p.stderr


def test_session_import_brainsight_responses_and_export_round_trip(tmp_path):
    bs = tmp_path / "brainsight.txt"
    rows = []
    rng = np.random.default_rng(5)
    expect = []
    for i in range(6):
        P = P_SIMNIBS.copy()
        P[:3, 3] += rng.uniform(-10, 10, 3)
        Tb = P @ F_BRAINSIGHT
        vals = [*Tb[:3, 3], *Tb[:3, 0], *Tb[:3, 1], *Tb[:3, 2]]
        pose = "\t".join(f"{v:.17g}" for v in vals) if i != 2 else "\t".join(["(null)"] * 12)
        p2p = f"{100 + 50 * i}" if i != 4 else "(null)"
        rows.append(f"Sample {i + 1}\t{i + 1}\t{pose}\t12:00:{i:02d}.000\t{p2p}")
        if i not in (2, 4):
            expect.append((P, 100 + 50 * i))
    bs.write_text(
        "# Version: 13\r\n# Coordinate system: NIfTI:Aligned\r\n# Encoding: UTF-8\r\n"
        "# Sample Name\tIndex\tLoc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\tm2n0\tm2n1\tm2n2\t"
        "Time\tEMG Peak-to-peak 1\r\n" + "\r\n".join(rows) + "\r\n"
    )
    out = tmp_path / "stimuli.csv"
    p = subprocess.run(
        [cli(), "session", "import", "--navigator", str(bs), "--muscles", "FDI", "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    d = corticomap.mapping.read_stimuli(str(out))
    assert d.muscles == ["FDI"]
    np.testing.assert_allclose(d.responses[:, 0], [e[1] for e in expect])
    np.testing.assert_allclose(d.poses, [e[0] for e in expect], atol=1e-12)
    # export the records as targets and read them back exactly
    for fmt, name in (("localite", "targets.xml"), ("brainsight", "targets.txt")):
        tgt = tmp_path / name
        p = subprocess.run(
            [cli(), "session", "export", "--poses", str(out), "--format", fmt, "--out", str(tgt)],
            capture_output=True,
            text=True,
        )
        assert p.returncode == 0, p.stderr
        back = navigator.read(str(tgt))
        np.testing.assert_array_equal(back.poses, d.poses)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"pose": P_SIMNIBS.tolist()}))
    tgt = tmp_path / "hotspot.xml"
    p = subprocess.run(
        [
            cli(),
            "session",
            "export",
            "--poses",
            str(plan),
            "--format",
            "localite",
            "--names",
            "hotspot",
            "--out",
            str(tgt),
        ],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    back = navigator.read(str(tgt))
    np.testing.assert_array_equal(back.poses[0], P_SIMNIBS)
    assert back.names == ["hotspot"]
    p = subprocess.run(
        [cli(), "session", "export", "--poses", str(plan), "--format", "visor", "--out", str(tmp_path / "x")],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and "localite or brainsight" in p.stderr


def test_session_import_writes_both_outputs_or_neither(tmp_path, monkeypatch):
    # The last rename (of the records) fails after the QC file was renamed: neither output may stay,
    # and no temporary file either (issue 10, class 3, for the Python verbs).
    from corticomap import cli as pycli

    xml, fif, _, _ = session_files(tmp_path)
    out, qc = tmp_path / "stimuli.csv", tmp_path / "qc.csv"
    real = os.replace
    calls = []

    def failing_replace(src, dst):
        calls.append(dst)
        if str(dst) == str(out):
            raise OSError(28, "No space left on device", str(dst))
        return real(src, dst)

    monkeypatch.setattr(pycli.os, "replace", failing_replace)
    code = pycli.main(["session", "import", "--navigator", str(xml), "--emg", str(fif), "--notch-hz", "50",
                       "--out", str(out), "--qc", str(qc)])
    assert code == 2 and str(out) in calls
    leftovers = sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(("stimuli", "qc")))
    assert leftovers == [], leftovers
