"""Maps of a whole study, computed serially or as Dask tasks, written back to the study store.

`map_study(store, coil, ...)` maps every chosen session (its cortex mesh and stimulation records, as
recorded in the store and checked against their sha256) with `corticomap.mapping.map`, and stores one
map per muscle x statistic (`<muscle>_<stat>`, as `corticomap map` names its arrays) with its parameters,
the input hashes, the package version and the computing time (docs/study.md, docs/scaling.md).

Unit of work: one session. Its field matrix (the expensive part, docs/benchmarks.md) is shared by all of
its muscles and statistics, so a task per session x muscle x statistic would recompute it; sessions are
independent, which is where the parallelism is.

With `permutations=N` / `bootstrap=B` (the FWE p map and the bootstrap hotspot region, docs/mapping.md) a
session is split further: one task maps it without resampling, and shards of `shard_size` resamples each
compute the null maxima (permutations) or replicate hotspots (bootstrap) of their slice of the seeded
sequence (`corticomap.mapping.map(..., permutation_slice=(begin, end))`). The client joins the slices in
order and forms the `_pfwe` map and the `_region<c>` mask with the engine's own functions
(`mapping.fwe_p_values`, `mapping.hotspot_region`). The sequence does not depend on the slicing, so the
result is bit-identical to one `corticomap map --permutations N --bootstrap B --seed S` run, whatever the
shard size and the scheduler.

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
MAP_OPTIONS = ("quantity", "field", "response_kind", "device", "grid_spacing", "permutations", "bootstrap", "seed",
               "confidence")
RESAMPLING = ("permutations", "bootstrap", "seed", "confidence")
DEFAULT_STATS = ("kendall",)
# Resamples per Dask task: enough that the field matrix every shard recomputes is a small part of the
# task, few enough that 1000 permutations spread over a few workers.
DEFAULT_SHARD_SIZE = 250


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


def resample_shard(cortex_path, stimuli_path, coil_path, stats, kind, begin, end, **options):
    """Resamples [begin, end) of a session's seeded permutation (kind "permutations") or bootstrap (kind
    "bootstrap") sequence; what a Dask worker runs for one shard. Returns {name: list}: the map maximum
    under each permutation (sorted) or the hotspot vertex of each replicate (in sequence order)."""
    from . import coil as _coil
    from . import io as _io
    from . import mapping as _mapping

    vertices, faces, _ = _io.read_mesh(cortex_path)
    stim = _mapping.read_stimuli(stimuli_path)
    slices = {"permutation_slice": (0, 0), "bootstrap_slice": (0, 0)}
    slices["permutation_slice" if kind == "permutations" else "bootstrap_slice"] = (begin, end)
    r = _mapping.map(vertices, faces, stim.poses, stim.responses, _coil.load(coil_path), stat=list(stats),
                     muscles=stim.muscles, didt=stim.didt, **slices, **options)
    parts = r.null_maxima if kind == "permutations" else r.bootstrap_hotspots
    return {name: list(v) for name, v in parts.items()}


def shard_ranges(total, shard_size):
    """[(begin, end)] covering 0..total in steps of shard_size."""
    if shard_size < 1:
        raise ValueError(f"shard_size {shard_size}: expected at least 1")
    return [(b, min(b + shard_size, total)) for b in range(0, total, shard_size)]


def join_resamples(result, cortex_path, null_parts, hotspot_parts, confidence=None):
    """Adds to a map_session result the `_pfwe` maps from the joined null maxima and the `_region<c>` masks
    from the joined replicate hotspots (parts in sequence order, {name: list} each); confidence None: the
    engine's default."""
    from . import io as _io
    from . import mapping as _mapping

    maps = result["maps"]
    best = {f"{h['muscle']}_{h['stat']}": int(h["hotspot_vertex"]) for h in result["hotspots"]}
    for name in (n for n in (null_parts[0] if null_parts else {}) if n in maps):
        null = np.sort(np.concatenate([part[name] for part in null_parts]))
        maps[name + "_pfwe"] = np.asarray(_mapping.fwe_p_values(maps[name], null))
    if hotspot_parts:
        vertices, faces, _ = _io.read_mesh(cortex_path)
        level = {} if confidence is None else {"confidence": confidence}
        for name in (n for n in hotspot_parts[0] if n in maps):
            hotspots = [v for part in hotspot_parts for v in part[name]]
            region = _mapping.hotspot_region(vertices, faces, best[name], hotspots, **level)
            maps[_mapping.region_array_name(name, region.confidence)] = np.asarray(region.mask)
    return result


def _session_tasks(cortex, stimuli, coil, stats, muscles, shard_size, options):
    """The tasks of one session, [(kind, function, args, kwargs)]: "map" (its maps without resampling),
    then one "permutations" / "bootstrap" task per shard, in sequence order."""
    plain = {k: v for k, v in options.items() if k not in RESAMPLING}
    tasks = [("map", map_session, (cortex, stimuli, coil, stats, muscles), plain)]
    seed = {"seed": options["seed"]} if "seed" in options else {}
    for kind in ("permutations", "bootstrap"):
        total = int(options.get(kind) or 0)
        for begin, end in shard_ranges(total, shard_size):
            tasks.append((kind, resample_shard, (cortex, stimuli, coil, stats, kind, begin, end),
                          {**plain, **seed, kind: total}))
    return tasks


def _join(results, cortex, options):
    """One session's result from its tasks' (kind, result) pairs, in task order."""
    out = next(r for kind, r in results if kind == "map")
    nulls = [r for kind, r in results if kind == "permutations"]
    boots = [r for kind, r in results if kind == "bootstrap"]
    if not nulls and not boots:
        return out
    return join_resamples(out, cortex, nulls, boots, options.get("confidence"))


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
              retries=3, recompute=False, progress=None, shard_size=DEFAULT_SHARD_SIZE, **options):
    """Maps the chosen sessions (default: all) and stores their maps; returns a summary dict
    {"scheduler", "workers", "seconds", "sessions", "computed", "tasks", "maps": [{"session", "name", "map_id",
    "cached", "seconds", "hotspot_vertex", "value"}]}. `options` are corticomap.mapping.map options
    (MAP_OPTIONS); with permutations / bootstrap the resamples run in shards of `shard_size` (module
    docstring). `progress(done, total)` is called after each task."""
    unknown = set(options) - set(MAP_OPTIONS)
    if unknown:
        raise ValueError(f"unknown mapping option(s) {', '.join(sorted(unknown))}; expected {', '.join(MAP_OPTIONS)}")
    for kind in ("permutations", "bootstrap"):
        if int(options.get(kind) or 0) < 0:
            raise ValueError(f"{kind} {options[kind]}: expected 0 (off) or more")
    stats = [stats] if isinstance(stats, str) else list(stats)
    if not os.path.isfile(coil):
        raise ValueError(f"{coil}: no such coil file")
    shard_ranges(0, shard_size)  # checks shard_size before any work
    coil_sha = _study.sha256_file(coil)
    keys = _sessions_to_map(store, sessions)
    jobs, out = [], []
    for key in keys:  # everything is checked before any work starts
        cortex, stimuli, params = _parameters(store, key, coil, coil_sha, stats, options)
        done = {} if recompute else store.maps_with_parameters(key, params)
        if done and (muscles is None or all(f"{m}_{s}" in done for m in muscles for s in stats)):
            out += [{"session": key, "name": n, "map_id": i, "cached": True} for n, i in sorted(done.items())]
            continue
        jobs.append((key, cortex, params, _session_tasks(cortex, stimuli, coil, stats, muscles, shard_size, options)))

    def store_result(key, params, r):
        for h in r["hotspots"]:
            name = f"{h['muscle']}_{h['stat']}"
            if name not in r["maps"]:
                continue
            # the resampling maps first: a stored base map then means its session is complete (resume)
            for extra in sorted(n for n in r["maps"] if n == name + "_pfwe" or n.startswith(name + "_region")):
                mid = store.add_map(key, extra, r["maps"][extra], params, seconds=r["seconds"])
                out.append({"session": key, "name": extra, "map_id": mid, "cached": False, "seconds": r["seconds"]})
            mid = store.add_map(key, name, r["maps"][name], params, seconds=r["seconds"])
            out.append({"session": key, "name": name, "map_id": mid, "cached": False, "seconds": r["seconds"],
                        "hotspot_vertex": int(h["hotspot_vertex"]), "value": float(h["value"])})

    t0 = time.perf_counter()
    n_workers = 1
    total = sum(len(tasks) for *_, tasks in jobs)
    if scheduler == "serial":
        k = 0
        for key, cortex, params, tasks in jobs:
            results = []
            for kind, fn, args, kwargs in tasks:
                results.append((kind, fn(*args, **kwargs)))
                k += 1
                if progress:
                    progress(k, total)
            store_result(key, params, _join(results, cortex, options))
    elif jobs:
        from dask.distributed import as_completed

        client, cluster = _client(scheduler, workers)
        try:
            n_workers = len(client.scheduler_info()["workers"])
            futures, pending = {}, {}
            for j, (key, _cortex, params, tasks) in enumerate(jobs):
                tag = f"{key.replace('/', '-')}-{params['stimuli_sha256'][:12]}"
                pending[j] = [None] * len(tasks)
                for t, (kind, fn, args, kwargs) in enumerate(tasks):
                    name = f"map-{tag}" if kind == "map" else f"{kind}-{tag}-{args[-2]}"
                    futures[client.submit(fn, *args, retries=retries, pure=False, key=name, **kwargs)] = (j, t, kind)
            for k, f in enumerate(as_completed(futures)):
                j, t, kind = futures[f]
                pending[j][t] = (kind, f.result())
                if all(r is not None for r in pending[j]):  # the session's last task: join, then store
                    key, cortex, params, _ = jobs[j]
                    store_result(key, params, _join(pending.pop(j), cortex, options))
                if progress:
                    progress(k + 1, total)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    out.sort(key=lambda m: (m["session"], m["name"]))
    return {"scheduler": scheduler, "workers": n_workers if scheduler != "serial" else 1,
            "seconds": time.perf_counter() - t0, "sessions": len(keys), "computed": len(jobs), "tasks": total,
            "maps": out}
