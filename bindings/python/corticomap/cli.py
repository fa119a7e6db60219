"""The verbs implemented in Python, run as `python -m corticomap.cli <verb> ...`; the C++ `corticomap`
program forwards them here (apps/cli/python_verbs.cpp), so `corticomap emg ...` and
`corticomap session ...` work like its other verbs: exit 0 on success, 2 for bad input (one
message naming the file and what was expected, no output written), 1 for internal errors.

Verbs (same names, defaults and JSON keys as the Python API):
  emg FILE [options] --out meps.csv           corticomap.emg.process
  session import --navigator FILE [--emg FILE] --out stimuli.csv
  session export --poses FILE --format localite|brainsight --out FILE
  study init|add-subject|add-session|import-session|add-target|targets|list|map|group-map|export STORE ...
                                              corticomap.study, .study_map, .group_map
  simulate targeting --head H --fiducials F --cortex C [--trials N --seed S ...]
                                              corticomap.targeting.simulate_targeting
To add a verb: a function verb_<name>(argv) -> int registered in VERBS (and its name in
apps/cli/python_verbs.cpp).
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

from . import emg as _emg

D = _emg.DEFAULTS


class BadInput(ValueError):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's exit code for usage errors is 2 already; keep one message form
        raise BadInput(f"{message}\n{self.format_usage().strip()}")  # format_usage() starts with "usage: "


def _pair(text, name):
    try:
        a, b = (float(x) for x in text.split(","))
    except ValueError:
        raise BadInput(f"--{name}: expected two numbers 'a,b', got '{text}'") from None
    return a, b


def _fmt_pair(p):
    return f"{p[0]:g},{p[1]:g}"


def _no_alias(out, inputs, flag="--out"):
    """Refuses an output that is one of the inputs, is not a regular file, or whose folder is missing
    or read-only (checked before any work, so a failed run writes nothing)."""
    for i in inputs:
        if i and os.path.exists(i) and os.path.exists(out) and os.path.samefile(out, i):
            raise BadInput(f"{flag} {out} is an input of this command: refusing to overwrite it")
    if os.path.exists(out) and not os.path.isfile(out):
        raise BadInput(f"{flag} {out} exists and is not a regular file")
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise BadInput(f"{flag} {out}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise BadInput(f"{flag} {out}: the folder {folder} is not writable")


def _add_emg_options(p):
    p.add_argument("--channels", help="comma list of EMG channels (default: all non-stim channels)")
    p.add_argument("--trigger", help="annotation description (or stim channel) that marks the pulses")
    p.add_argument("--sfreq", type=float, help="sampling rate (Hz) of plain epochs (.npy/.csv)")
    p.add_argument("--epoch-start-ms", type=float, help="time (ms) of the first epoch sample relative to the pulse")
    p.add_argument("--window-ms", default=_fmt_pair(D["window_ms"]), help="MEP window after the pulse, ms")
    p.add_argument("--background-ms", default=_fmt_pair(D["background_ms"]), help="pre-stimulus background window, ms")
    p.add_argument(
        "--background-max-uV",
        type=float,
        default=D["background_max_uV"],
        help="background RMS above this marks a pre-activated pulse (rejected)",
    )
    p.add_argument("--band-hz", default=_fmt_pair(D["band_hz"]), help="zero-phase band-pass, Hz (thesis 1.6-1000)")
    p.add_argument("--notch-hz", type=float, default=D["notch_hz"], help="optional zero-phase notch (50 or 60)")
    p.add_argument(
        "--artifact-ms",
        default=_fmt_pair(D["artifact_ms"]),
        help="stimulus artefact blanked (linear) before filtering, ms",
    )


def _emg_options(a):
    return dict(
        channels=a.channels.split(",") if a.channels else None,
        trigger=a.trigger,
        sfreq=a.sfreq,
        epoch_start_ms=a.epoch_start_ms,
        window_ms=_pair(a.window_ms, "window-ms"),
        background_ms=_pair(a.background_ms, "background-ms"),
        background_max_uV=a.background_max_uV,
        band_hz=_pair(a.band_hz, "band-hz"),
        notch_hz=a.notch_hz,
        artifact_ms=_pair(a.artifact_ms, "artifact-ms"),
    )


def verb_emg(argv):
    p = _Parser(
        prog="corticomap emg",
        description="EMG -> MEP peak-to-peak amplitudes (uV), latencies and QC "
        "(rejected, reason, latency_ms, background_uV); rules in corticomap/emg.py",
    )
    p.add_argument("file", help="EMG: .vhdr, .edf, .bdf, .fif (with triggers) or epochs .npy/.csv")
    _add_emg_options(p)
    p.add_argument(
        "--running-median",
        type=int,
        default=D["running_median"],
        help="thesis 5.4: running median of this odd size over the pulses in time order (0: off)",
    )
    p.add_argument("--out", required=True, help="MEP table CSV (one row per pulse)")
    a = p.parse_args(argv)
    _no_alias(a.out, [a.file])
    rec, meps = _emg.process(a.file, **_emg_options(a))
    if a.running_median:
        meps.amplitude_uV = _emg.running_median(meps.amplitude_uV, a.running_median)
    meps.write_csv(a.out)
    summary = {"emg": {"path": a.file, "sfreq": rec.sfreq, "notes": rec.notes, **meps.to_dict()}, "out": a.out}
    for k in ("amplitude_uV", "latency_ms", "background_uV", "rejected", "reason"):
        summary["emg"].pop(k)
    print(json.dumps(summary, indent=2))
    return 0


def _session_import(argv):
    from . import navigator

    p = _Parser(
        prog="corticomap session import",
        description="navigator export (+ EMG) -> stimulation records CSV for `corticomap map`",
    )
    p.add_argument(
        "--navigator", required=True, help="Localite TriggerMarkers/InstrumentMarkers XML or Brainsight .txt"
    )
    p.add_argument(
        "--localite-frame",
        default=navigator.DEFAULT_LOCALITE_FRAME,
        help="auto (the file's coordinateSpace), ras, lps or image",
    )
    p.add_argument("--t1", default="", help="T1 NIfTI navigated on (Localite image frame, Brainsight's own frame)")
    p.add_argument("--emg", help="EMG recording with one trigger per navigator pulse (else the navigator's responses)")
    p.add_argument("--muscles", help="comma list naming the response columns (default: EMG channel names)")
    p.add_argument(
        "--pair-tolerance-ms",
        type=float,
        default=D["pair_tolerance_ms"],
        help="navigator and EMG pulse intervals must agree within this",
    )
    _add_emg_options(p)
    p.add_argument(
        "--site-radius-mm",
        type=float,
        default=0.0,
        help="average the pulses of a site (coil centres within this of the site's first pulse; 0: off)",
    )
    p.add_argument(
        "--running-median",
        type=int,
        default=D["running_median"],
        help="thesis 5.4: running median of this odd size over the sites in pulse order (0: off)",
    )
    p.add_argument("--qc", help="per-pulse QC CSV (tracked, kept, reason, amplitudes, latencies, background)")
    p.add_argument("--out", required=True, help="stimulation records CSV")
    a = p.parse_args(argv)
    _no_alias(a.out, [a.navigator, a.emg, a.t1])
    if a.qc:
        _no_alias(a.qc, [a.navigator, a.emg, a.t1], "--qc")
        if os.path.abspath(a.qc) == os.path.abspath(a.out):
            raise BadInput(f"--qc and --out are the same file {a.out}")
    nav = navigator.read(a.navigator, localite_frame=a.localite_frame, t1=a.t1)
    n = len(nav)
    summary = {"navigator": nav.to_dict()}
    meps = None
    if a.emg:
        rec, meps = _emg.process(a.emg, **_emg_options(a))
        summary["pairing"] = _emg.pair_with_navigator(
            nav.time_ms, meps.trigger_times_ms, a.navigator, a.emg, a.pair_tolerance_ms
        )
        responses = meps.amplitude_uV.copy()
        responses[meps.rejected] = np.nan
        names = a.muscles.split(",") if a.muscles else list(meps.channels)
        summary["emg"] = {
            "path": a.emg,
            "sfreq": rec.sfreq,
            "notes": rec.notes,
            "channels": meps.channels,
            "n_rejected": int(meps.rejected.sum()),
        }
    else:
        if not nav.muscles:
            raise BadInput(f"{a.navigator}: the file holds no responses ({nav.format}): give the EMG with --emg")
        responses = np.array(nav.responses)
        names = a.muscles.split(",") if a.muscles else list(nav.muscles)
    if len(names) != responses.shape[1]:
        raise BadInput(f"--muscles: {len(names)} names for {responses.shape[1]} response columns")
    tr = navigator.records(nav, responses, names)
    reasons = {i: why for i, why in tr.dropped}
    if meps is not None:
        for i in np.flatnonzero(meps.rejected):
            reasons[int(i)] = meps.reason[int(i)]
    out_poses, out_y, out_didt = np.array(tr.poses), np.array(tr.responses), np.array(tr.didt)
    if a.site_radius_mm > 0 and len(out_poses):
        labels = _emg.sites_by_distance(out_poses[:, :3, 3], a.site_radius_mm)
        first = [labels.index(k) for k in dict.fromkeys(labels)]
        _, out_y, counts = _emg.average_by_site(out_y, labels)
        out_poses, out_didt = out_poses[first], out_didt[first]  # the site's first pulse stands for it
        summary["sites"] = {"radius_mm": a.site_radius_mm, "n_sites": len(first), "pulses_per_site": counts.tolist()}
    if a.running_median:
        out_y = _emg.running_median(out_y, a.running_median)
    from . import mapping

    if len(out_poses) < 3:
        raise BadInput(
            f"{a.navigator}: only {len(out_poses)} mappable pulses/sites (need 3); not mapped: "
            + "; ".join(f"pulse {i + 1}: {r}" for i, r in sorted(reasons.items()))
        )
    mapping.check_stimuli(out_poses, out_y, names, list(out_didt))  # before anything is written
    qc_text = None
    if a.qc:
        qc_rows = [
            {
                "tracked": int(nav.tracked[i]),
                "kept": int(i in set(tr.kept) and i not in reasons),
                "reason": reasons.get(i, ""),
            }
            for i in range(n)
        ]
        qc_text = _qc_text(nav, meps, qc_rows)
    # Both outputs or neither: each is written under a temporary name next to it, and both are
    # renamed into place only after both were written (as the C++ verbs' OutputFiles commit).
    stem, ext = os.path.splitext(a.out)
    tmp_out, tmp_qc = f"{stem}.tmp-{os.getpid()}{ext}", f"{a.qc}.tmp-{os.getpid()}" if a.qc else None
    renamed = []
    try:
        mapping.write_stimuli(tmp_out, out_poses, out_y, names, list(out_didt))
        if a.qc:
            with open(tmp_qc, "w", encoding="utf-8") as f:
                f.write(qc_text)
            os.replace(tmp_qc, a.qc)
            renamed.append(a.qc)
        os.replace(tmp_out, a.out)
    except BaseException as e:
        for t in (tmp_out, tmp_qc, *renamed):  # a QC file already in place goes too: both or neither
            if t and os.path.exists(t):
                os.remove(t)
        if isinstance(e, OSError):
            raise BadInput(f"{e.filename or a.out}: cannot write ({e.strerror})") from None
        raise
    summary.update(
        {
            "n_records": int(len(out_poses)),
            "muscles": names,
            "not_mapped": [{"pulse": i + 1, "line": nav.lines[i], "reason": r} for i, r in sorted(reasons.items())],
            "warnings": list(tr.warnings),
            "out": a.out,
        }
    )
    print(json.dumps(summary, indent=2))
    for i, r in sorted(reasons.items()):
        print(
            f"corticomap session import: pulse {i + 1} ({a.navigator}:{nav.lines[i]}) not mapped: {r}", file=sys.stderr
        )
    return 0


def _qc_text(nav, meps, rows):
    """The per-pulse QC CSV (pulse, line, tracked, kept, reason, time_ms, then per EMG channel its
    amplitude, latency and background)."""
    cols = ["pulse", "line", "tracked", "kept", "reason", "time_ms"]
    if meps is not None:
        for c in meps.channels:
            cols += [f"{c}_uV", f"{c}_latency_ms", f"{c}_background_uV"]
    lines = [",".join(cols)]
    for i, r in enumerate(rows):
        vals = [
            str(i + 1),
            str(nav.lines[i]),
            str(r["tracked"]),
            str(r["kept"]),
            _emg._csv_text(r["reason"]),
            _emg._num(nav.time_ms[i]),
        ]
        if meps is not None:
            for k in range(len(meps.channels)):
                vals += [
                    _emg._num(meps.amplitude_uV[i, k]),
                    _emg._num(meps.latency_ms[i, k]),
                    _emg._num(meps.background_uV[i, k]),
                ]
        lines.append(",".join(vals))
    return "\n".join(lines) + "\n"


def _text_or_json(path):
    """(text, parsed JSON or None when the file is not a JSON object) of an input file."""
    if not os.path.exists(path):
        raise BadInput(f"{path}: no such file")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if not text.lstrip().startswith("{"):
        return text, None
    try:
        return text, json.loads(text)
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}:{e.lineno}: malformed JSON ({e.msg})") from None


def _read_poses(path):
    """Poses from a plan target/grid JSON ('pose' or 'targets'[].pose), a stimulation CSV or a 4x4 file."""
    from . import mapping
    text, j = _text_or_json(path)
    if j is not None:
        items = j["targets"] if "targets" in j else [j]
        try:
            return np.array([np.array(t["pose"], dtype=float) for t in items]).reshape(-1, 4, 4)
        except (KeyError, TypeError, ValueError):
            raise BadInput(
                f"{path}: expected 'pose' (4x4) or 'targets' with a 'pose' each (corticomap plan target/grid output)"
            ) from None
    first = next((ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#")), "")
    if "pos_x" in first:
        return np.array(mapping.read_stimuli(path).poses)
    try:
        m = np.loadtxt(path, ndmin=2)
    except ValueError as e:
        raise BadInput(f"{path}: expected a 4x4 pose file, a stimulation CSV or plan JSON ({e})") from None
    if m.shape != (4, 4):
        raise BadInput(f"{path}: expected 4 rows of 4 numbers, got shape {m.shape}")
    return m[None]


def _session_export(argv):
    from . import navigator

    p = _Parser(
        prog="corticomap session export",
        description="coil poses -> Localite InstrumentMarkers XML or Brainsight targets",
    )
    p.add_argument("--poses", required=True, help="plan target/grid JSON, stimulation records CSV or a 4x4 pose file")
    p.add_argument("--format", required=True, help="localite or brainsight")
    p.add_argument("--names", help="comma list of marker/target names (default 1, 2, ...)")
    p.add_argument("--out", required=True, help="output file (.xml for Localite, .txt for Brainsight)")
    a = p.parse_args(argv)
    _no_alias(a.out, [a.poses])
    poses = _read_poses(a.poses)
    names = a.names.split(",") if a.names else []
    navigator.write_targets(a.out, a.format, poses, names)
    print(json.dumps({"format": a.format, "n_targets": int(len(poses)), "out": a.out}, indent=2))
    return 0


def verb_session(argv):
    subs = {"import": _session_import, "export": _session_export}
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: corticomap session import|export [options]   (corticomap session <sub> --help)")
        return 0 if argv else 2
    if argv[0] not in subs:
        raise BadInput(f"unknown sub-verb '{argv[0]}': expected import or export")
    return subs[argv[0]](argv[1:])


def _study_parser(sub, description):
    p = _Parser(prog=f"corticomap study {sub}", description=description)
    p.add_argument("store", help="study store (SQLite file; arrays in STORE.arrays/)")
    return p


def _registration(path):
    """T_image_from_head (+ residual RMS) from `corticomap register` JSON or a 4x4 text file."""
    _, j = _text_or_json(path)
    if j is not None:
        try:
            return np.array(j["T_image_from_head"], dtype=float), j.get("inlier_rms_mm")
        except (KeyError, TypeError, ValueError):
            raise BadInput(f"{path}: expected 'T_image_from_head' (4x4; corticomap register output)") from None
    poses = _read_poses(path)
    if len(poses) != 1:
        raise BadInput(f"{path}: expected one 4x4 T_image_from_head, got {len(poses)}")
    return poses[0], None


def _study_pose(path):
    poses = _read_poses(path)
    if len(poses) != 1:
        raise BadInput(f"{path}: expected one coil pose, got {len(poses)}")
    return poses[0]


def verb_study(argv):
    from . import study
    subs = ("init", "add-subject", "add-session", "import-session", "add-target", "targets", "list", "map",
            "group-map", "export")
    if not argv or argv[0] in ("-h", "--help"):
        print(f"usage: corticomap study {'|'.join(subs)} STORE [options]   (corticomap study <sub> --help)")
        return 0 if argv else 2
    sub, rest = argv[0], argv[1:]
    if sub not in subs:
        raise BadInput(f"unknown sub-verb '{sub}': expected one of {', '.join(subs)}")
    if sub == "init":
        a = _study_parser(sub, "creates a study store (or migrates an older one)").parse_args(rest)
        with study.open_store(a.store, create=True) as s:
            print(json.dumps({"store": s.path, "schema_version": s.schema_version()}, indent=2))
        return 0
    if sub == "add-subject":
        p = _study_parser(sub, "adds a subject")
        p.add_argument("name")
        a = p.parse_args(rest)
        with study.open_store(a.store) as s:
            print(json.dumps({"subject": a.name, "id": s.add_subject(a.name)}, indent=2))
        return 0
    if sub == "add-session":
        p = _study_parser(sub, "adds a session with its registration, head model and stimulation records")
        p.add_argument("--subject", required=True)
        p.add_argument("--name", required=True, help="session name (unique within the subject)")
        p.add_argument("--date", default="")
        p.add_argument("--registration", help="T_image_from_head: `corticomap register` JSON or a 4x4 file")
        p.add_argument("--residual-rms-mm", type=float,
                       help="registration residual RMS (default: the JSON's inlier_rms_mm)")
        p.add_argument("--head-model", help="head model / mesh file (path + sha256 recorded)")
        p.add_argument("--cortex", help="cortex mesh the session is mapped on (path + sha256 recorded)")
        p.add_argument("--calibration", help="`corticomap calibrate` JSON the session ran with (X, Y, Z stored)")
        p.add_argument("--sphere-reg", help="the cortex mesh's sphere registration (FreeSurfer ?h.sphere.reg), for "
                       "group maps across cortices")
        p.add_argument("--stimuli", action="append", default=[], help="stimulation records file (repeatable)")
        a = p.parse_args(rest)
        T, rms = _registration(a.registration) if a.registration else (None, None)
        if a.residual_rms_mm is not None:
            rms = a.residual_rms_mm
        with study.open_store(a.store) as s:
            sid = s.add_session(a.subject, a.name, T, rms, a.head_model, a.stimuli, a.date, cortex=a.cortex,
                                calibration=a.calibration, sphere_reg=a.sphere_reg)
            print(json.dumps({"session": f"{a.subject}/{a.name}", "id": sid}, indent=2))
        return 0
    if sub in _STUDY_COMPUTE:
        return _STUDY_COMPUTE[sub](sub, rest)
    if sub == "add-target":
        p = _study_parser(sub, "stores a target coil pose (kept in the image frame)")
        p.add_argument("--session", required=True, help="SUBJECT/SESSION that defines the target")
        p.add_argument("--name", required=True)
        p.add_argument("--pose", required=True, help="4x4 pose file, plan target JSON or one-row stimulation CSV")
        p.add_argument("--frame", default="image", help="frame of --pose: image, or head (the session's head frame)")
        a = p.parse_args(rest)
        pose = _study_pose(a.pose)
        with study.open_store(a.store) as s:
            tid = s.add_target(a.session, a.name, pose, a.frame)
            print(json.dumps({"target": a.name, "session": a.session, "id": tid}, indent=2))
        return 0
    if sub == "targets":
        p = _study_parser(sub, "a session's targets: image frame, or re-approached in another session's head frame "
                          "(q' = T2^-1 T1 q)")
        p.add_argument("--session", required=True, help="SUBJECT/SESSION that defined the targets")
        p.add_argument("--in-session", help="SUBJECT/SESSION whose head frame the poses are given in")
        a = p.parse_args(rest)
        with study.open_store(a.store) as s:
            if a.in_session:
                poses, frame = study.targets_in_session(s, a.session, a.in_session), f"head of {a.in_session}"
            else:
                poses, frame = s.targets(a.session), "image"
        print(json.dumps({"session": a.session, "frame": frame,
                          "targets": [{"name": n, "pose": P.tolist()} for n, P in poses.items()]}, indent=2))
        return 0
    a = _study_parser(sub, "subjects, sessions and counts").parse_args(rest)
    with study.open_store(a.store) as s:
        print(json.dumps(s.summary(), indent=2))
    return 0


def _study_map(sub, rest):
    from . import study, study_map
    p = _study_parser(sub, "maps the study's sessions (cortex + stimulation records from the store) and stores "
                      "the maps; serially, on a local Dask cluster or on a Dask scheduler (docs/scaling.md)")
    p.add_argument("--coil", required=True, help="coil model file (path + sha256 recorded with each map)")
    p.add_argument("--session", action="append", default=[], help="SUBJECT/SESSION to map (repeatable; default all)")
    p.add_argument("--stat", default=",".join(study_map.DEFAULT_STATS),
                   help="comma list of statistics (as `corticomap map --stat`)")
    p.add_argument("--muscles", help="comma list of response columns (default: all)")
    p.add_argument("--quantity", help="field quantity (default: corticomap map's)")
    p.add_argument("--field", help="grid or exact (default: corticomap map's)")
    p.add_argument("--device", help="auto, opencl or cpu (default: corticomap map's)")
    p.add_argument("--permutations", type=int, help="FWE p map from this many permutations (as `corticomap map`)")
    p.add_argument("--bootstrap", type=int, help="hotspot region from this many bootstrap replicates")
    p.add_argument("--seed", type=int, help="of the permutations and replicates (default: corticomap map's)")
    p.add_argument("--confidence", type=float, help="of the bootstrap region (default: corticomap map's)")
    p.add_argument("--shard-size", type=int, default=study_map.DEFAULT_SHARD_SIZE,
                   help="permutations or replicates per Dask task (the result does not depend on it)")
    p.add_argument("--scheduler", default="local", help="serial, local (a LocalCluster here) or tcp://HOST:PORT")
    p.add_argument("--workers", type=int, default=2, help="worker processes of --scheduler local")
    p.add_argument("--retries", type=int, default=3, help="times a task is rerun after its worker died")
    p.add_argument("--recompute", action="store_true", help="recompute maps already stored with these parameters")
    a = p.parse_args(rest)
    options = {k: getattr(a, k) for k in ("quantity", "field", "device", "permutations", "bootstrap", "seed",
                                          "confidence") if getattr(a, k) is not None}

    def progress(done, total):
        print(f"corticomap study map: {done}/{total} tasks", file=sys.stderr, flush=True)

    with study.open_store(a.store) as s:
        r = study_map.map_study(s, a.coil, a.session or None, a.stat.split(","),
                                a.muscles.split(",") if a.muscles else None, a.scheduler, a.workers, a.retries,
                                a.recompute, progress, a.shard_size, **options)
    print(json.dumps(r, indent=2))
    return 0


def _study_group_map(sub, rest):
    from . import group_map, io, study
    p = _study_parser(sub, "per-vertex mean, std and hotspot fraction of one map across subjects (one template "
                      "surface)")
    p.add_argument("--map", required=True, help="map name, e.g. APB_kendall")
    p.add_argument("--session", action="append", default=[], help="SUBJECT/SESSION (repeatable; default all)")
    p.add_argument("--floor", type=float, default=group_map.DEFAULT_FLOOR, help="hotspot region: within this "
                   "fraction of each subject's maximum")
    p.add_argument("--template", help="template cortex mesh (e.g. meshes/fsaverage5_pial_lh.vtp); maps on other "
                   "cortices are resampled onto it by their sphere registration (add-session --sphere-reg)")
    p.add_argument("--template-sphere",
                   help="the template's registration sphere (e.g. meshes/fsaverage5_sphere_lh.vtp)")
    p.add_argument("--out", required=True, help="output .vtp (template surface with the group arrays)")
    a = p.parse_args(rest)
    if not a.out.endswith(".vtp"):
        raise BadInput(f"--out {a.out}: expected a .vtp file")
    _no_alias(a.out, [a.store] + [p for p in (a.template, a.template_sphere) if p])
    with study.open_store(a.store) as s:
        g = group_map.group_map(s, a.map, a.session or None, a.floor, a.template, a.template_sphere)
    if g["cortex_path"] is None:
        raise BadInput(f"{a.store}: the maps '{a.map}' have no cortex mesh recorded")
    _no_alias(a.out, [a.store, g["cortex_path"]])
    vertices, faces, _ = io.read_mesh(g["cortex_path"])
    io.write_vtp(a.out, vertices, faces, {f"{a.map}_{k}": g[k] for k in ("mean", "std", "hotspot_fraction")})
    hv = g["hotspot_vertex"]
    print(json.dumps({"map": a.map, "n_subjects": g["n_subjects"], "subjects": g["subjects"], "sessions": g["sessions"],
                      "floor": g["floor"], "hotspot_vertex": hv, "hotspot_mm": np.asarray(vertices)[hv].tolist(),
                      "mean_at_hotspot": float(g["mean"][hv]), "cortex": g["cortex_path"], "resampled": g["resampled"],
                      "out": a.out}, indent=2))
    return 0


def _study_export(sub, rest):
    import shutil
    import tempfile

    from . import io, study
    p = _study_parser(sub, "writes the study to a folder: study.json (sessions, registrations, targets, maps with "
                      "their parameters) and each session's maps (.npy, and .vtp on its cortex mesh)")
    p.add_argument("--out", required=True, help="output folder (must not exist)")
    a = p.parse_args(rest)
    out = os.path.abspath(a.out)
    if os.path.exists(out):
        raise BadInput(f"--out {a.out}: exists already; export writes a new folder")
    parent = os.path.dirname(out)
    if not os.path.isdir(parent) or not os.access(parent, os.W_OK):
        raise BadInput(f"--out {a.out}: the folder {parent} does not exist or is not writable")
    tmp = tempfile.mkdtemp(prefix=".export-", dir=parent)
    try:
        with study.open_store(a.store) as s:
            doc = s.summary()
            for subj in doc["subjects"]:
                for sess in subj["sessions"]:
                    key = f"{subj['name']}/{sess['name']}"
                    sess["targets"] = {n: P.tolist() for n, P in s.targets(key).items()}
                    sess["registration"] = s.registration(key)[0].tolist() if sess["registered"] else None
                    cal = s.calibration(key)
                    sess["calibration"] = None if cal is None else {
                        k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in cal.items()}
                    folder = os.path.join(tmp, subj["name"], sess["name"])
                    maps, arrays = [], {}
                    for map_id, _, name in (m for m in s.maps() if m[1] == key):
                        array, meta = s.load_map(map_id)
                        os.makedirs(folder, exist_ok=True)
                        np.save(os.path.join(folder, f"{name}-{map_id}.npy"), array, allow_pickle=False)
                        maps.append({"id": map_id, "file": f"{subj['name']}/{sess['name']}/{name}-{map_id}.npy",
                                     **{k: meta[k] for k in ("name", "sha256", "parameters", "package_version",
                                                             "seconds", "created")}})
                        arrays[name] = array  # the newest map of each name goes into the .vtp
                    sess["maps"] = maps
                    cortex = s.cortex(key) if sess["cortex"] else None
                    if arrays and cortex:
                        v, f, _ = io.read_mesh(cortex[0])
                        if all(np.asarray(x).shape[0] == len(v) for x in arrays.values()):
                            io.write_vtp(os.path.join(folder, "maps.vtp"), v, f, arrays)
                            sess["vtp"] = f"{subj['name']}/{sess['name']}/maps.vtp"
        with open(os.path.join(tmp, "study.json"), "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=2)
        os.rename(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    n_maps = sum(len(x["maps"]) for subj in doc["subjects"] for x in subj["sessions"])
    print(json.dumps({"out": a.out, "subjects": len(doc["subjects"]), "maps": n_maps}, indent=2))
    return 0


def _study_import_session(sub, rest):
    """`session import` (navigator export [+ EMG] -> stimulation records) into the store's files folder,
    then `add-session` with those records, in one step."""
    import contextlib
    import io as _stringio

    from . import study
    p = _study_parser(sub, "imports a navigator session (as `corticomap session import`) and adds it to the study")
    p.add_argument("--subject", required=True)
    p.add_argument("--name", required=True, help="session name (unique within the subject)")
    p.add_argument("--date", default="")
    p.add_argument("--registration", help="T_image_from_head: `corticomap register` JSON or a 4x4 file")
    p.add_argument("--head-model", help="head model / mesh file")
    p.add_argument("--cortex", help="cortex mesh the session is mapped on")
    p.add_argument("--calibration", help="`corticomap calibrate` JSON the session ran with")
    p.add_argument("--sphere-reg", help="the cortex mesh's sphere registration (FreeSurfer ?h.sphere.reg)")
    a, session_args = p.parse_known_args(rest)
    if "--out" in session_args:
        raise BadInput("study import-session: no --out (the records go to STORE.files/SUBJECT/SESSION/stimuli.csv)")
    with study.open_store(a.store) as s:
        s.subject_id(a.subject)
        if f"{a.subject}/{a.name}" in s.session_keys():
            raise BadInput(f"{a.store}: session '{a.subject}/{a.name}' exists already")
        folder = os.path.join(s.path + ".files", a.subject, a.name)
        records = os.path.join(folder, "stimuli.csv")
        if os.path.exists(records):
            raise BadInput(f"{records}: exists already (left by an earlier import?); remove it first")
        T, rms = _registration(a.registration) if a.registration else (None, None)
        os.makedirs(folder, exist_ok=True)
        text = _stringio.StringIO()
        try:
            with contextlib.redirect_stdout(text):
                _session_import([*session_args, "--out", records])
            sid = s.add_session(a.subject, a.name, T, rms, a.head_model, [records], a.date, cortex=a.cortex,
                                calibration=a.calibration, sphere_reg=a.sphere_reg)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(records)
            with contextlib.suppress(OSError):
                os.removedirs(folder)  # the folders this call made, as far as they are empty
            raise
    summary = json.loads(text.getvalue())
    print(json.dumps({"session": f"{a.subject}/{a.name}", "id": sid, "stimuli": records,
                      "n_records": summary.get("n_records"), "not_mapped": summary.get("not_mapped", [])}, indent=2))
    return 0


_STUDY_COMPUTE = {"map": _study_map, "group-map": _study_group_map, "export": _study_export,
                  "import-session": _study_import_session}

def _simulate_targeting(argv):
    from . import targeting as tg

    p = _Parser(
        prog="corticomap simulate targeting",
        description="End-to-end targeting accuracy ([Matthaeus2008] Sec. 6.1.1.3, Table 6.4): per trial a qr36 "
        "calibration on simulated poses, a registration of simulated digitised points, then each landmark targeted "
        "through head-marker and robot noise; prints the markdown table of docs/planning.md (median / 95th "
        "percentile of the coil-centre error, the orientation error and the field-maximum shift on the cortex).",
    )
    p.add_argument("--head", required=True, help="head surface mesh (image frame, mm)")
    p.add_argument("--fiducials", required=True, help="JSON: nasion, lpa, rpa and the landmarks (or landmarks_10_20)")
    p.add_argument("--cortex", required=True, help="cortex mesh for the field maximum (image frame, mm)")
    TD = tg.DEFAULTS
    p.add_argument("--coil", default=TD["coil"], help="coil file or shipped coil name (default %(default)s)")
    p.add_argument("--trials", type=int, default=TD["trials"], help="(default %(default)s)")
    p.add_argument("--seed", type=int, default=TD["seed"], help="(default %(default)s)")
    p.add_argument("--landmarks", default=tg.landmarks_name(tg.DEFAULT_LANDMARKS), help="name:yaw_deg,... "
                   "(default %(default)s)")
    p.add_argument("--calibration-poses", type=int, default=TD["calibration_poses"], help="(default %(default)s)")
    p.add_argument("--digitized-points", type=int, default=TD["digitized_points"], help="(default %(default)s)")
    p.add_argument("--head-jitter", default=_fmt_pair(TD["head_jitter"]),
                   help="mm,deg of the head-marker reading (default %(default)s)")
    p.add_argument("--robot-noise", default=_fmt_pair(TD["robot_noise"]),
                   help="mm,deg of the robot pose (default %(default)s)")
    p.add_argument("--out", help="JSON of the result (every trial) here")
    a = p.parse_args(argv)
    if a.out:
        _no_alias(a.out, [a.head, a.fiducials, a.cortex, a.coil])
    r = tg.simulate_targeting(
        a.head, a.fiducials, a.cortex, coil=a.coil, trials=a.trials, seed=a.seed,
        landmarks=tg.parse_landmarks(a.landmarks), calibration_poses=a.calibration_poses,
        digitized_points=a.digitized_points, head_jitter=_pair(a.head_jitter, "head-jitter"),
        robot_noise=_pair(a.robot_noise, "robot-noise"))
    if a.out:
        _emg.write_text_atomically(a.out, json.dumps(r.to_dict(), indent=2) + "\n")
    print(r.table())
    return 0


def verb_simulate(argv):
    """The simulations implemented in Python (the C++ `corticomap simulate` forwards these)."""
    subs = {"targeting": _simulate_targeting}
    if not argv or argv[0] not in subs:
        raise BadInput(f"expected a sub-verb: {', '.join(subs)}")
    return subs[argv[0]](argv[1:])


VERBS = {"emg": verb_emg, "session": verb_session, "study": verb_study, "simulate": verb_simulate}


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in VERBS:
        print(f"corticomap.cli: expected a verb: {', '.join(VERBS)}", file=sys.stderr)
        return 2
    verb = argv[0]
    try:
        return VERBS[verb](argv[1:])
    except SystemExit as e:  # --help
        return int(e.code or 0)
    except ValueError as e:  # BadInput, EmgError, corticomap.InputError
        print(f"corticomap {verb}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"corticomap {verb}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
