"""Maps of a whole study, computed serially or as Dask tasks, written back to the study store.

`map_study(store, coil, ...)` maps every chosen session (its cortex mesh and stimulation records, as
recorded in the store and checked against their sha256) with `corticomap.mapping.map`, and stores one
map per muscle x statistic (`<muscle>_<stat>`, as `corticomap map` names its arrays) with its parameters,
the input hashes, the package version and the computing time (docs/study.md, docs/scaling.md).

Unit of work: one session. Its field matrix (the expensive part, docs/benchmarks.md) is shared by all of
its muscles and statistics, so a task per session x muscle x statistic would recompute it; sessions are
independent, which is where the parallelism is.

Schedulers (`scheduler=`):
  "serial"          in this process, one session after the other;
  "local"           a `distributed.LocalCluster` of `workers` processes on this machine (the default);
  "tcp://HOST:PORT" an existing Dask scheduler (a multi-node cluster: docs/scaling.md).
Workers only compute: they receive paths and options and return arrays; the client alone writes the
store, after each task's result arrives (a killed client leaves the maps stored so far, each complete).
A worker that dies mid-task is replaced by its nanny and Dask reruns the task elsewhere (`retries`).
The result does not depend on the scheduler: the same function runs on the same inputs (the mapping
engine is deterministic for given inputs, README), so the stored arrays are bit-identical, which their
content hashes show.

Maps already in the store with the same name, session and parameters are not recomputed (`recompute=`),
so an interrupted `study map` resumes where it stopped.
"""
from __future__ import annotations

import os
import time

import numpy as np

from . import study as _study

# Options forwarded to corticomap.mapping.map (same names and defaults as `corticomap map`).
MAP_OPTIONS = ("quantity", "field", "response_kind", "device", "grid_spacing")
DEFAULT_STATS = ("kendall",)


def map_session(cortex_path, stimuli_path, coil_path, stats, muscles=None, **options):
    """One session's maps (a pure function of its inputs; what a Dask worker runs).
    Returns {"maps": {name: float32 array}, "hotspots": [...], "seconds": wall time of the mapping}."""
    from . import coil as _coil
    from . import io as _io
    from . import mapping as _mapping

    t0 = time.perf_counter()
    vertices, faces, _ = _io.read_mesh(cortex_path)
    stim = _mapping.read_stimuli(stimuli_path)
    coil = _coil.load(coil_path)
    r = _mapping.map(vertices, faces, stim.poses, stim.responses, coil, stat=list(stats), muscles=stim.muscles,
                     didt=stim.didt, **options)
    maps = {name: np.asarray(a) for name, a in r.maps.items()}
    if muscles is not None:
        keep = {f"{m}_{s}" for m in muscles for s in stats}
        maps = {k: v for k, v in maps.items() if k in keep}
    hotspots = [h.to_dict() for h in r.hotspots]
    return {"maps": maps, "hotspots": hotspots, "seconds": time.perf_counter() - t0}


def _sessions_to_map(store, sessions):
    if sessions:
        return [store.session_key(store.session_id(s)) for s in sessions]
    return store.session_keys()


def _parameters(store, session, coil_path, coil_sha, stats, options):
    cortex = store.cortex(session)
    stimuli = store.stimulation_files(session)
    if cortex is None:
        raise ValueError(f"{store.path}: session '{session}' has no cortex mesh (add it with "
                         f"`corticomap study add-session ... --cortex FILE`)")
    if len(stimuli) != 1:
        raise ValueError(f"{store.path}: session '{session}' has {len(stimuli)} stimulation record files; "
                         "`study map` maps sessions with exactly one")
    params = {"cortex_sha256": cortex[1], "stimuli_sha256": stimuli[0][1], "coil": os.path.abspath(coil_path),
              "coil_sha256": coil_sha, "stats": list(stats), **options}
    return cortex[0], stimuli[0][0], params


def _client(scheduler, workers):
    """A Dask client for `scheduler` ('local' or an address); a clear error when none is reachable."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as e:  # requirements.txt has dask[distributed]
        raise ValueError(f"--scheduler {scheduler}: Dask is not installed ({e}); "
                         "pip install 'dask[distributed]'") from None
    if scheduler == "local":
        if workers < 1:
            raise ValueError(f"--workers {workers}: expected at least 1")
        # One thread per worker process: the mapping engine uses the machine's cores itself (OpenCL / OpenMP).
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        return Client(cluster), cluster
    if not scheduler.startswith(("tcp://", "tls://", "inproc://", "ucx://")):
        raise ValueError(f"--scheduler {scheduler}: expected serial, local or a scheduler address such as "
                         "tcp://HOST:8786")
    try:
        return Client(scheduler, timeout="5s"), None
    except (OSError, TimeoutError) as e:
        raise ValueError(f"--scheduler {scheduler}: no Dask scheduler reachable there ({e})") from None


def map_study(store, coil, sessions=None, stats=DEFAULT_STATS, muscles=None, scheduler="local", workers=2,
              retries=3, recompute=False, progress=None, **options):
    """Maps the chosen sessions (default: all) and stores their maps; returns a summary dict
    {"scheduler", "workers", "seconds", "maps": [{"session", "name", "map_id", "cached", "seconds",
    "hotspot_vertex", "value"}]}. `options` are corticomap.mapping.map options (MAP_OPTIONS).
    `progress(done, total)` is called after each session."""
    unknown = set(options) - set(MAP_OPTIONS)
    if unknown:
        raise ValueError(f"unknown mapping option(s) {', '.join(sorted(unknown))}; expected {', '.join(MAP_OPTIONS)}")
    stats = [stats] if isinstance(stats, str) else list(stats)
    if not os.path.isfile(coil):
        raise ValueError(f"{coil}: no such coil file")
    coil_sha = _study.sha256_file(coil)
    keys = _sessions_to_map(store, sessions)
    jobs, out = [], []
    for key in keys:  # everything is checked before any work starts
        cortex, stimuli, params = _parameters(store, key, coil, coil_sha, stats, options)
        done = {} if recompute else store.maps_with_parameters(key, params)
        if done and (muscles is None or all(f"{m}_{s}" in done for m in muscles for s in stats)):
            out += [{"session": key, "name": n, "map_id": i, "cached": True} for n, i in sorted(done.items())]
            continue
        jobs.append((key, cortex, stimuli, params))

    def store_result(key, params, r):
        for h in r["hotspots"]:
            name = f"{h['muscle']}_{h['stat']}"
            if name not in r["maps"]:
                continue
            mid = store.add_map(key, name, r["maps"][name], params, seconds=r["seconds"])
            out.append({"session": key, "name": name, "map_id": mid, "cached": False, "seconds": r["seconds"],
                        "hotspot_vertex": int(h["hotspot_vertex"]), "value": float(h["value"])})

    t0 = time.perf_counter()
    n_workers = 1
    if scheduler == "serial":
        for k, (key, cortex, stimuli, params) in enumerate(jobs):
            store_result(key, params, map_session(cortex, stimuli, coil, stats, muscles, **options))
            if progress:
                progress(k + 1, len(jobs))
    elif jobs:
        from dask.distributed import as_completed

        client, cluster = _client(scheduler, workers)
        try:
            n_workers = len(client.scheduler_info()["workers"])
            futures = {}
            for key, cortex, stimuli, params in jobs:
                f = client.submit(map_session, cortex, stimuli, coil, stats, muscles, retries=retries, pure=False,
                                  key=f"map-{key.replace('/', '-')}-{params['stimuli_sha256'][:12]}", **options)
                futures[f] = (key, params)
            for k, f in enumerate(as_completed(futures)):
                key, params = futures[f]
                store_result(key, params, f.result())
                if progress:
                    progress(k + 1, len(jobs))
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    out.sort(key=lambda m: (m["session"], m["name"]))
    return {"scheduler": scheduler, "workers": n_workers if scheduler != "serial" else 1,
            "seconds": time.perf_counter() - t0, "sessions": len(keys), "computed": len(jobs), "maps": out}

