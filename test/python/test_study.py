"""Study store (corticomap.study): concurrent writers, a killed writer, re-approach against the analytic
composition q' = T2^-1 T1 q, refusal of newer schemas and changed files, and the CLI round trip."""
import json
import multiprocessing
import os
import signal
import sqlite3
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from corticomap import study
from cli_support import corticomap_cli

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _rigid(rng, scale=100.0):
    T = np.eye(4)
    T[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    T[:3, 3] = rng.uniform(-scale, scale, 3)
    return T


def _new_store(tmp_path):
    s = study.open_store(str(tmp_path / "study.db"), create=True)
    s.add_subject("s01")
    return s


def _add_sessions(path, prefix, n, barrier):
    with study.open_store(path) as s:
        barrier.wait(30)  # both processes hold an open store, then write at the same time
        for i in range(n):
            s.add_session("s01", f"{prefix}{i}", np.eye(4), 0.5)


def test_schema_wal_and_foreign_keys(tmp_path):
    with _new_store(tmp_path) as s:
        assert s.schema_version() == study.SCHEMA_VERSION
        assert s.conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert s.conn.execute("PRAGMA foreign_keys").fetchone()[0] == 1
        with pytest.raises(sqlite3.IntegrityError):
            s.conn.execute("INSERT INTO sessions (subject_id, name, created) VALUES (99, 'x', '')")


def test_two_processes_add_sessions_at_once(tmp_path):
    path = str(tmp_path / "study.db")
    _new_store(tmp_path).close()
    ctx = multiprocessing.get_context("fork")  # no connection is open in this process at the fork
    barrier = ctx.Barrier(2)
    procs = [ctx.Process(target=_add_sessions, args=(path, p, 15, barrier)) for p in ("a", "b")]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
        assert p.exitcode == 0
    with study.open_store(path) as s:
        names = {x["name"] for x in s.summary()["subjects"][0]["sessions"]}
    assert names == {f"{p}{i}" for p in "ab" for i in range(15)}


_KILLED_WRITER = """
import sys, time
import numpy as np
from corticomap import study
s = study.open_store(sys.argv[1])
with s.transaction() as c:   # the rows add_session writes, then the process hangs before COMMIT
    sid = c.execute("INSERT INTO sessions (subject_id, name, created) VALUES (1, 'half', '')").lastrowid
    c.execute("INSERT INTO registrations VALUES (?, '[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]', 0.3)", (sid,))
    c.execute("INSERT INTO targets (session_id, name, T_image_from_coil) VALUES (?, 't', '[]')", (sid,))
    print("written", flush=True)
    time.sleep(60)
"""


def test_killed_writer_leaves_nothing_half_written(tmp_path):
    path = str(tmp_path / "study.db")
    _new_store(tmp_path).close()
    p = subprocess.Popen([sys.executable, "-c", _KILLED_WRITER, path], stdout=subprocess.PIPE, text=True,
                         env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert p.stdout.readline().strip() == "written"
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    with study.open_store(path) as s:
        assert s.conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        for table in ("sessions", "registrations", "targets"):
            assert s.conn.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0] == 0
        s.add_session("s01", "half", np.eye(4), 0.3)  # the lock is free again and the name unused
        assert s.session_id("s01/half") == 1


def test_reapproach_matches_analytic_composition(tmp_path):
    rng = np.random.default_rng(7)
    T1, T2 = _rigid(rng), _rigid(rng)
    pose_head1 = _rigid(rng, 80.0)  # the target defined in session 1's head frame
    with _new_store(tmp_path) as s:
        s.add_session("s01", "one", T1, 0.4)
        s.add_session("s01", "two", T2, 0.4)
        s.add_target("s01/one", "hand", pose_head1, frame="head")
        np.testing.assert_allclose(s.targets("s01/one")["hand"], T1 @ pose_head1, atol=1e-12)
        got = study.targets_in_session(s, "s01/one", "s01/two")["hand"]
        np.testing.assert_allclose(got, np.linalg.inv(T2) @ T1 @ pose_head1, atol=1e-9)
        # The same head in both sessions (T2 = T1): the target comes back exactly.
        s.add_session("s01", "same", T1, 0.4)
        np.testing.assert_allclose(study.targets_in_session(s, "s01/one", "s01/same")["hand"], pose_head1, atol=1e-9)
    # A perturbed re-registration (rotation of `deg` about a random axis through the head origin plus a
    # shift of `mm`) moves the target by at most |shift| + |p| * angle and turns it by exactly `deg`.
    for deg, mm in ((0.5, 0.3), (1.0, 1.0), (2.0, 0.0)):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        shift = rng.normal(size=3)
        shift *= mm / np.linalg.norm(shift)
        D = np.eye(4)
        D[:3, :3] = Rotation.from_rotvec(np.radians(deg) * axis).as_matrix()
        D[:3, 3] = shift
        T2p = T1 @ D  # head frame of session 2 = session 1's, perturbed by D
        r = study.repeatability(T1, T2p, pose_head1)
        q = pose_head1[:3, 3]
        bound = mm + np.linalg.norm(q) * np.radians(deg)
        assert r["distance_mm"] <= bound + 1e-9
        expected = np.linalg.norm(np.linalg.inv(D)[:3, :3] @ q + np.linalg.inv(D)[:3, 3] - q)
        assert r["distance_mm"] == pytest.approx(expected, abs=1e-9)
        assert r["angle_deg"] == pytest.approx(deg, abs=1e-9)
        assert study.repeatability(T1, T2p, q)["distance_mm"] == pytest.approx(expected, abs=1e-9)


def test_targets_across_subjects_refused(tmp_path):
    with _new_store(tmp_path) as s:
        s.add_subject("s02")
        s.add_session("s01", "a", np.eye(4))
        s.add_session("s02", "b", np.eye(4))
        with pytest.raises(ValueError, match="different subjects"):
            study.targets_in_session(s, "s01/a", "s02/b")


def test_newer_schema_refused(tmp_path):
    path = str(tmp_path / "study.db")
    _new_store(tmp_path).close()
    c = sqlite3.connect(path)
    c.execute("UPDATE schema_version SET version = ?", (study.SCHEMA_VERSION + 1,))
    c.commit()
    c.close()
    with pytest.raises(ValueError, match=rf"study\.db.*version {study.SCHEMA_VERSION + 1}.*\({study.SCHEMA_VERSION}\)"):
        study.open_store(path)


def test_changed_or_missing_files_refused(tmp_path):
    mesh = tmp_path / "head.stl"
    mesh.write_text("solid head\nendsolid head\n")
    stim = tmp_path / "stimuli.csv"
    stim.write_text("pos_x\n1\n")
    with _new_store(tmp_path) as s:
        s.add_session("s01", "a", np.eye(4), head_model=str(mesh), stimulations=[str(stim)])
        assert s.head_model_path("s01/a") == str(mesh)
        mesh.write_text("solid other\nendsolid other\n")
        with pytest.raises(ValueError, match=r"head\.stl: head model file changed"):
            s.head_model_path("s01/a")
        with pytest.raises(ValueError, match=r"head\.stl: head model changed"):
            s.add_session("s01", "b", np.eye(4), head_model=str(mesh))
        assert [x["name"] for x in s.summary()["subjects"][0]["sessions"]] == ["a"]  # nothing written
        stim.unlink()
        with pytest.raises(ValueError, match=r"stimuli\.csv: stimulation records file is missing"):
            s.stimulation_paths("s01/a")


def test_map_arrays_content_addressed(tmp_path):
    with _new_store(tmp_path) as s:
        s.add_session("s01", "a", np.eye(4))
        a = np.arange(12, dtype=np.float64).reshape(3, 4)
        mid = s.add_map("s01/a", "tau", a, {"statistic": "kendall", "seed": 1}, seconds=0.25)
        got, meta = s.load_map(mid)
        np.testing.assert_array_equal(got, a)
        assert meta["parameters"] == {"statistic": "kendall", "seed": 1} and meta["package_version"]
        f = os.path.join(s.arrays_dir, meta["sha256"] + ".npy")
        with open(f, "r+b") as fh:
            fh.seek(-1, os.SEEK_END)
            fh.write(b"\x01")
        with pytest.raises(ValueError, match="map array file changed"):
            s.load_map(mid)


def test_cli_round_trip(tmp_path):
    cli = corticomap_cli("study")
    store = str(tmp_path / "study.db")
    rng = np.random.default_rng(3)
    T1, T2, P = _rigid(rng), _rigid(rng), _rigid(rng, 60.0)
    np.savetxt(tmp_path / "t1.txt", T1)
    (tmp_path / "t2.json").write_text(json.dumps({"T_image_from_head": T2.tolist(), "inlier_rms_mm": 0.7}))
    np.savetxt(tmp_path / "pose.txt", P)

    def run(*args, code=0):
        r = subprocess.run([cli, "study", *args], capture_output=True, text=True)
        assert r.returncode == code, r.stderr
        return json.loads(r.stdout) if code == 0 else r.stderr

    assert run("init", store)["schema_version"] == study.SCHEMA_VERSION
    run("add-subject", store, "s01")
    run("add-session", store, "--subject", "s01", "--name", "one", "--registration", str(tmp_path / "t1.txt"),
        "--residual-rms-mm", "0.4")
    run("add-session", store, "--subject", "s01", "--name", "two", "--registration", str(tmp_path / "t2.json"))
    run("add-target", store, "--session", "s01/one", "--name", "hand", "--pose", str(tmp_path / "pose.txt"),
        "--frame", "head")
    out = run("targets", store, "--session", "s01/one", "--in-session", "s01/two")
    np.testing.assert_allclose(out["targets"][0]["pose"], np.linalg.inv(T2) @ T1 @ P, atol=1e-9)
    listing = run("list", store)
    assert [x["residual_rms_mm"] for x in listing["subjects"][0]["sessions"]] == [0.4, 0.7]
    # Bad input: exit 2, one message, nothing written.
    assert "no session 's01/three'" in run("add-target", store, "--session", "s01/three", "--name", "x",
                                           "--pose", str(tmp_path / "pose.txt"), code=2)
    (tmp_path / "bad.txt").write_text("1 2 3\n")
    assert "bad.txt" in run("add-session", store, "--subject", "s01", "--name", "three", "--registration",
                            str(tmp_path / "bad.txt"), code=2)
    assert "unknown sub-verb" in run("frobnicate", store, code=2)
    assert "no study store" in run("list", str(tmp_path / "none.db"), code=2)
    assert not os.path.exists(tmp_path / "none.db")
    assert run("list", store) == listing


def test_calibration_stored_with_the_session(tmp_path):
    cli = corticomap_cli("simulate")
    data, cal = tmp_path / "cal.csv", tmp_path / "cal.json"
    for args in (["simulate", "calibration", "--n", "40", "--seed", "3", "--out", data],
                 ["calibrate", "--data", data, "--out", cal]):
        r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    doc = json.load(open(cal))
    with _new_store(tmp_path) as s:
        s.add_session("s01", "a", np.eye(4), calibration=str(cal))
        got = s.calibration("s01/a")
        for k in "XYZ":
            np.testing.assert_array_equal(got[k], np.array(doc[k]))
        assert got["method"] == doc["method"] and got["sha256"] == study.sha256_file(str(cal))
        assert s.summary()["subjects"][0]["sessions"][0]["calibrated"] is True
        assert s.calibration("s01/a") is not None and s.add_session("s01", "b") and s.calibration("s01/b") is None
        bad = tmp_path / "bad.json"
        bad.write_text(json.dumps({**doc, "Y": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}))
        with pytest.raises(ValueError, match=r"bad\.json: Y: expected a rigid transform"):
            s.add_session("s01", "c", calibration=str(bad))
        assert [x["name"] for x in s.summary()["subjects"][0]["sessions"]] == ["a", "b"]  # nothing written


def test_version_1_store_is_migrated_keeping_its_rows(tmp_path):
    path = str(tmp_path / "v1.db")
    c = sqlite3.connect(path)
    for sql in study.MIGRATIONS[0]:
        c.execute(sql)
    c.execute("CREATE TABLE schema_version (version INTEGER NOT NULL)")
    c.execute("INSERT INTO schema_version VALUES (1)")
    c.execute("INSERT INTO subjects (name, created) VALUES ('old', 'then')")
    c.execute("INSERT INTO sessions (subject_id, name, created) VALUES (1, 'one', 'then')")
    c.commit()
    c.close()
    with study.open_store(path) as s:
        assert s.schema_version() == study.SCHEMA_VERSION == 4
        assert s.session_keys() == ["old/one"] and s.cortex("old/one") is None and s.calibration("old/one") is None
        assert s.sphere_registration("old/one") is None
        mesh = tmp_path / "cortex.vtp"
        mesh.write_text("a mesh")
        s.add_session("old", "two", cortex=str(mesh))  # the new columns work
        assert s.cortex("old/two") == (str(mesh), study.sha256_file(str(mesh)))
        sphere = os.path.join(ROOT, "meshes", "fsaverage5_sphere_lh.vtp")  # schema 4: a sphere registration
        s.add_session("old", "three", cortex=os.path.join(ROOT, "meshes", "fsaverage5_pial_lh.vtp"), sphere_reg=sphere)
        assert s.sphere_registration("old/three") == (sphere, study.sha256_file(sphere))
