"""Maps of a whole study (corticomap.study_map, .group_map; `corticomap study map|group-map|export`):
a 6-session simulated study mapped serially and on a Dask LocalCluster with 2 workers gives bit-identical
maps (equal content hashes); a worker killed mid-run is replaced and the study completes with the same
maps; an unreachable scheduler is a clear error; the group map equals the per-subject-then-across-
subjects summary computed here by hand; export writes what the store holds."""
import json
import os
import subprocess
import time

import numpy as np
import pytest

from cli_support import corticomap_cli
from corticomap import coil as cm_coil
from corticomap import group_map, io, mapping, study, study_map

distributed = pytest.importorskip("distributed")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORTEX = os.path.join(ROOT, "meshes", "fsaverage5_pial_lh.vtp")
SCALP = os.path.join(ROOT, "meshes", "fsaverage_head.vtp")
COIL = os.path.join(ROOT, "coils", "MagStim-70.json")
# Subjects s1..s3, two sessions each; hotspots planted at different vertices of the hand knob region.
SESSIONS = [(f"s{k}", f"day{d}", 4526 + 37 * k, 10 * k + d) for k in (1, 2, 3) for d in (1, 2)]


def _mesh(path):
    v, f, _ = io.read_mesh(path)
    return v, f


@pytest.fixture(scope="module")
def session_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("sessions")
    cv, cf = _mesh(CORTEX)
    sv, sf = _mesh(SCALP)
    coil = cm_coil.load(COIL)
    files = []
    for subject, name, hotspot, seed in SESSIONS:
        r = mapping.simulate(cv, cf, sv, sf, coil, hotspot, n=30, seed=seed, noise=0.2)
        path = str(d / f"{subject}_{name}.csv")
        mapping.write_stimuli(path, r.poses, r.responses, r.muscles, r.didt)
        files.append(path)
    return files


def _store(tmp_path, session_files, name="study.db"):
    s = study.open_store(str(tmp_path / name), create=True)
    for subject in sorted({x[0] for x in SESSIONS}):
        s.add_subject(subject)
    for (subject, name_, _, _), f in zip(SESSIONS, session_files):
        s.add_session(subject, name_, np.eye(4), 0.5, stimulations=[f], cortex=CORTEX)
    return s


def _hashes(store):
    return {(key, name): store.load_map(i)[1]["sha256"] for i, key, name in store.maps()}


def test_local_cluster_is_bit_identical_to_serial(tmp_path, session_files):
    with _store(tmp_path, session_files, "serial.db") as a, _store(tmp_path, session_files, "local.db") as b:
        ra = study_map.map_study(a, COIL, stats=["kendall", "pearson"], scheduler="serial")
        rb = study_map.map_study(b, COIL, stats=["kendall", "pearson"], scheduler="local", workers=2)
        assert rb["workers"] == 2 and rb["computed"] == 6 and len(rb["maps"]) == 12
        ha, hb = _hashes(a), _hashes(b)
        assert len(ha) == 12 and ha == hb  # same bytes (sha256 of the .npy) for every session x muscle x stat
        for m in rb["maps"]:
            assert m["cached"] is False and 0 <= m["hotspot_vertex"] < 10242
        # The planted hotspot is found (within the usual error of a 30-pulse session).
        cv, _ = _mesh(CORTEX)
        for (subject, name, hotspot, _) in SESSIONS:
            m = [x for x in ra["maps"] if x["session"] == f"{subject}/{name}" and x["name"] == "APB_kendall"][0]
            assert np.linalg.norm(cv[m["hotspot_vertex"]] - cv[hotspot]) < 15.0
        # A second run finds every map stored with the same parameters and computes nothing.
        again = study_map.map_study(b, COIL, stats=["kendall", "pearson"], scheduler="serial")
        assert again["computed"] == 0 and all(m["cached"] for m in again["maps"]) and _hashes(b) == hb


def test_killed_worker_is_replaced_and_the_study_completes(tmp_path, session_files):
    from dask.distributed import Client, LocalCluster

    with _store(tmp_path, session_files, "serial.db") as a:
        study_map.map_study(a, COIL, scheduler="serial", device="cpu")
        expected = _hashes(a)
    killed = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster, set_as_default=False) as watcher, _store(tmp_path, session_files, "killed.db") as b:

        def kill_a_busy_worker(done, total):
            if killed or done != 1:
                return
            pids = watcher.run(os.getpid)
            for _ in range(200):  # a worker that holds a running task (the other one may be between tasks)
                busy = [w for w, keys in watcher.processing().items() if keys and w in pids]
                if busy:
                    os.kill(pids[busy[0]], 9)
                    killed.append((busy[0], watcher.processing()[busy[0]]))
                    return
                time.sleep(0.01)

        r = study_map.map_study(b, COIL, scheduler=cluster.scheduler_address, device="cpu",
                                progress=kill_a_busy_worker)
        assert killed, "no worker was busy when the first session finished"
        assert r["computed"] == 6 and _hashes(b) == expected
        assert b.conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"


def test_permutation_and_bootstrap_shards_join_to_one_unsharded_run(tmp_path, session_files):
    """Resamples as Dask tasks (shards of the seeded sequences): serial and LocalCluster runs with
    different shard sizes store the same bytes, and these equal one `map --permutations --bootstrap`."""
    opts = {"permutations": 11, "bootstrap": 9, "seed": 7}
    chosen = ["s2/day2"]
    with _store(tmp_path, session_files, "serial.db") as a, _store(tmp_path, session_files, "local.db") as b:
        ra = study_map.map_study(a, COIL, chosen, scheduler="serial", shard_size=4, **opts)
        rb = study_map.map_study(b, COIL, chosen, scheduler="local", workers=2, shard_size=6, **opts)
        assert ra["tasks"] == 1 + 3 + 3 and rb["tasks"] == 1 + 2 + 2
        names = {m["name"] for m in ra["maps"]}
        assert names == {"APB_kendall", "APB_kendall_pfwe", "APB_kendall_region95"}
        assert _hashes(a) == _hashes(b) and len(_hashes(a)) == 3
        cv, cf = _mesh(CORTEX)
        coil = cm_coil.load(COIL)
        for key, f in (("s2/day2", session_files[3]),):
            stim = mapping.read_stimuli(f)
            one = mapping.map(cv, cf, stim.poses, stim.responses, coil, stat=["kendall"], muscles=stim.muscles,
                              didt=stim.didt, **opts)
            stored = {n: a.load_map(i)[0] for i, k, n in a.maps() if k == key}
            for name in names:
                np.testing.assert_array_equal(stored[name], one.maps[name], err_msg=f"{key} {name}")
            assert 0 < stored["APB_kendall_region95"].sum() < len(cv)
        # The shards' parts are the engine's: null maxima sorted, one replicate hotspot per bootstrap.
        stim = mapping.read_stimuli(session_files[0])
        part = study_map.resample_shard(CORTEX, session_files[0], COIL, ["kendall"], "permutations", 3, 9, **opts)
        assert len(part["APB_kendall"]) == 6 and part["APB_kendall"] == sorted(part["APB_kendall"])
        with pytest.raises(ValueError, match="shard_size 0: expected at least 1"):
            study_map.map_study(a, COIL, chosen, scheduler="serial", shard_size=0, **opts)
        with pytest.raises(ValueError, match=r"permutation_slice: expected 0 <= begin <= end <= 11, got \[10, 30\)"):
            mapping.map(cv, cf, stim.poses, stim.responses, coil, permutations=11, permutation_slice=(10, 30))


def test_unreachable_scheduler_and_bad_input_are_clear_errors(tmp_path, session_files):
    with _store(tmp_path, session_files) as s:
        with pytest.raises(ValueError, match=r"tcp://127\.0\.0\.1:9: no Dask scheduler reachable"):
            study_map.map_study(s, COIL, scheduler="tcp://127.0.0.1:9")
        with pytest.raises(ValueError, match="expected serial, local or a scheduler address"):
            study_map.map_study(s, COIL, scheduler="lcoal")
        with pytest.raises(ValueError, match="no such coil file"):
            study_map.map_study(s, str(tmp_path / "none.json"), scheduler="serial")
        with pytest.raises(ValueError, match="unknown mapping option"):
            study_map.map_study(s, COIL, scheduler="serial", grid_spaceing=2.0)
        s.add_session("s1", "nocortex", np.eye(4), stimulations=[session_files[0]])
        with pytest.raises(ValueError, match="'s1/nocortex' has no cortex mesh"):
            study_map.map_study(s, COIL, scheduler="serial")
        assert s.maps() == []  # everything is checked before any work: nothing stored
        os.rename(session_files[0], session_files[0] + ".moved")
        try:
            with pytest.raises(ValueError, match="stimulation records file is missing"):
                study_map.map_study(s, COIL, sessions=["s1/day1"], scheduler="serial")
        finally:
            os.rename(session_files[0] + ".moved", session_files[0])


def test_group_map_equals_the_summary_by_hand(tmp_path):
    rng = np.random.default_rng(5)
    arrays = {(subj, day): rng.normal(size=50) for subj in ("a", "b", "c") for day in (1, 2)}
    arrays[("c", 3)] = rng.normal(size=50)  # subject c has three sessions: it still counts once
    with study.open_store(str(tmp_path / "g.db"), create=True) as s:
        for subj in ("a", "b", "c"):
            s.add_subject(subj)
        for (subj, day), a in arrays.items():
            s.add_session(subj, f"d{day}", np.eye(4))
            s.add_map(f"{subj}/d{day}", "APB_kendall", a, {"cortex_sha256": "t"})
        g = group_map.group_map(s, "APB_kendall")
    per_subject = {}
    for (subj, _), a in arrays.items():
        per_subject.setdefault(subj, []).append(a)
    means = [np.mean(per_subject[k], axis=0) for k in ("a", "b", "c")]
    for v in range(50):  # vertex by vertex, plain Python
        xs = [m[v] for m in means]
        mu = sum(xs) / 3
        assert g["mean"][v] == pytest.approx(mu, abs=1e-12)
        assert g["std"][v] == pytest.approx((sum((x - mu) ** 2 for x in xs) / 2) ** 0.5, abs=1e-12)
        in_region = [x >= max(m) - 0.15 * abs(max(m)) for x, m in zip(xs, means)]
        assert g["hotspot_fraction"][v] == pytest.approx(sum(in_region) / 3, abs=1e-12)
    assert g["n_subjects"] == 3 and g["hotspot_vertex"] == int(np.argmax(np.mean(means, axis=0)))
    with study.open_store(str(tmp_path / "g.db")) as s:
        s.add_session("a", "other", np.eye(4))
        s.add_map("a/other", "APB_kendall", np.zeros(50), {"cortex_sha256": "another"})
        with pytest.raises(ValueError, match="2 different cortex meshes"):
            group_map.group_map(s, "APB_kendall")
        with pytest.raises(ValueError, match="no map named 'ADM_kendall'"):
            group_map.group_map(s, "ADM_kendall")


def test_cli_map_group_map_export(tmp_path, session_files):
    cli = corticomap_cli("study")
    store = str(tmp_path / "cli.db")

    def run(*args, code=0):
        r = subprocess.run([cli, "study", *map(str, args)], capture_output=True, text=True, timeout=600)
        assert r.returncode == code, r.stderr
        return json.loads(r.stdout) if code == 0 else r.stderr

    run("init", store)
    for subject in ("s1", "s2", "s3"):
        run("add-subject", store, subject)
    for (subject, name, _, _), f in zip(SESSIONS, session_files):
        run("add-session", store, "--subject", subject, "--name", name, "--stimuli", f, "--cortex", CORTEX)
    r = run("map", store, "--coil", COIL, "--scheduler", "serial", "--device", "cpu")
    assert r["computed"] == 6 and {m["name"] for m in r["maps"]} == {"APB_kendall"}
    out = tmp_path / "group.vtp"
    g = run("group-map", store, "--map", "APB_kendall", "--out", out)
    assert g["n_subjects"] == 3 and len(g["sessions"]) == 6
    arrays = io.read_vtp_arrays(str(out))
    with study.open_store(store) as s:
        ref = group_map.group_map(s, "APB_kendall")
    np.testing.assert_allclose(arrays["APB_kendall_mean"], ref["mean"], rtol=1e-6, atol=1e-7)
    exported = tmp_path / "export"
    e = run("export", store, "--out", exported)
    assert e["maps"] == 6
    doc = json.load(open(exported / "study.json"))
    m = doc["subjects"][0]["sessions"][0]["maps"][0]
    with study.open_store(store) as s:
        np.testing.assert_array_equal(np.load(exported / m["file"]), s.load_map(m["id"])[0])
    assert "APB_kendall" in io.read_vtp_arrays(str(exported / doc["subjects"][0]["sessions"][0]["vtp"]))
    # Bad input: exit 2, one message, nothing written.
    assert "exists already" in run("export", store, "--out", exported, code=2)
    assert "expected a .vtp" in run("group-map", store, "--map", "APB_kendall", "--out", tmp_path / "g.txt", code=2)
    assert "no Dask scheduler reachable" in run("map", store, "--coil", COIL, "--scheduler", "tcp://127.0.0.1:9",
                                                "--recompute", code=2)
    assert not (tmp_path / "g.txt").exists()


def test_cli_import_session_equals_session_import(tmp_path):
    import test_navigator as N

    xml, fif, _, _ = N.session_files(tmp_path)
    cli = corticomap_cli("study")
    store = str(tmp_path / "imp.db")
    for args in (["init", store], ["add-subject", store, "s1"]):
        assert subprocess.run([cli, "study", *args], capture_output=True).returncode == 0
    r = subprocess.run([cli, "study", "import-session", store, "--subject", "s1", "--name", "day1", "--navigator",
                        str(xml), "--emg", str(fif), "--notch-hz", "50", "--cortex", CORTEX],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    ref = tmp_path / "ref.csv"  # the same import through `session import`
    p = subprocess.run([cli, "session", "import", "--navigator", str(xml), "--emg", str(fif), "--notch-hz", "50",
                        "--out", str(ref)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert got["n_records"] == 20 and open(got["stimuli"]).read() == ref.read_text()
    with study.open_store(store) as s:
        assert s.stimulation_files("s1/day1")[0][0] == got["stimuli"] and s.cortex("s1/day1")[0] == CORTEX
    # Bad input (counts disagree): exit 2, no session, no records file left.
    (tmp_path / "x").mkdir()
    xml2, fif2, _, _ = N.session_files(tmp_path / "x", n_markers=23)
    r = subprocess.run([cli, "study", "import-session", store, "--subject", "s1", "--name", "day2", "--navigator",
                        str(xml2), "--emg", str(fif2)], capture_output=True, text=True)
    assert r.returncode == 2 and "has 23 pulses" in r.stderr
    with study.open_store(store) as s:
        assert s.session_keys() == ["s1/day1"]
    assert not os.path.exists(store + ".files/s1/day2")


def test_joined_region_mask_is_named_by_the_engine(tmp_path):
    """join_resamples names the joined region mask with the engine's own mapping.region_array_name (the
    name MapResult.maps and the .vtp use: std::lround, halves away from zero), so confidence 0.125 gives
    '_region13' as `map --bootstrap --confidence 0.125` does (Python's round(12.5) would give 12)."""
    assert mapping.region_array_name("APB_kendall", 0.95) == "APB_kendall_region95"
    assert mapping.region_array_name("APB_kendall", 0.125) == "APB_kendall_region13"
    v = np.array([[50, 0, 0], [-50, 0, 0], [0, 50, 0], [0, -50, 0], [0, 0, 50], [0, 0, -50]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    path = str(tmp_path / "octahedron.vtp")
    io.write_vtp(path, v, f)
    result = {"maps": {"APB_kendall": np.zeros(6)},
              "hotspots": [{"muscle": "APB", "stat": "kendall", "hotspot_vertex": 4}]}
    out = study_map.join_resamples(result, path, [], [{"APB_kendall": [4, 4, 2]}], confidence=0.125)
    assert set(out["maps"]) == {"APB_kendall", "APB_kendall_region13"}
    assert out["maps"]["APB_kendall_region13"][4] == 1.0
