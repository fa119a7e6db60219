"""Group maps: per-vertex summaries of one map (e.g. APB_kendall) across the subjects of a study.

All maps must lie on one common surface: the same template cortex mesh (equal sha256, e.g. fsaverage5
for every subject, as `study map` records it). Subjects mapped on their own cortex must be resampled
onto the template first (FreeSurfer sphere registration); that resampling is not part of this module.

Each subject counts once: its sessions' maps are averaged first, then the subjects are summarised:
  mean, std (sample standard deviation, ddof = 1; 0 for one subject), n_subjects, and
  hotspot_fraction: the fraction of subjects whose hotspot region contains the vertex, a subject's region
  being the vertices within `floor` (default 0.15, the thesis' colour floor [Matthaeus2008] 4.5.2) of its
  own maximum, value >= max - floor * |max|.
"""
from __future__ import annotations

import numpy as np

DEFAULT_FLOOR = 0.15


def group_summary(subject_maps, floor=DEFAULT_FLOOR):
    """subject_maps: {subject: [array (n_vertices,) per session]}. Returns {"mean", "std", "hotspot_fraction"}
    arrays (n_vertices,) and "n_subjects"."""
    if not subject_maps:
        raise ValueError("group map: no maps to summarise")
    if not (0 <= floor <= 1):
        raise ValueError(f"floor {floor}: expected a fraction in [0, 1]")
    per_subject = []
    n = None
    for subject, maps in subject_maps.items():
        a = np.asarray([np.asarray(m, dtype=float).ravel() for m in maps])
        if n is None:
            n = a.shape[1]
        if a.shape[1] != n:
            raise ValueError(f"group map: subject '{subject}' has maps of {a.shape[1]} vertices, expected {n} "
                             "(one common surface)")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"group map: subject '{subject}' has non-finite map values")
        per_subject.append(a.mean(axis=0))
    S = np.asarray(per_subject)
    tops = S.max(axis=1, keepdims=True)
    in_region = S >= tops - floor * np.abs(tops)
    return {"mean": S.mean(axis=0), "std": S.std(axis=0, ddof=1) if len(S) > 1 else np.zeros(n),
            "hotspot_fraction": in_region.mean(axis=0), "n_subjects": len(S)}


def group_map(store, name, sessions=None, floor=DEFAULT_FLOOR):
    """The group summary of map `name` over the chosen sessions (default: every session holding it; the
    newest map of that name per session). Returns (summary dict as group_summary plus "subjects",
    "sessions", "cortex_path", "cortex_sha256", "hotspot_vertex" = argmax of the mean)."""
    rows = store.maps(name)
    if not rows:
        raise ValueError(f"{store.path}: no map named '{name}'")
    newest = {}
    for map_id, key, _ in rows:
        newest[key] = map_id
    if sessions:
        wanted = [store.session_key(store.session_id(s)) for s in sessions]
        missing = [k for k in wanted if k not in newest]
        if missing:
            raise ValueError(f"{store.path}: no map '{name}' in session(s) {', '.join(missing)}")
        newest = {k: newest[k] for k in wanted}
    by_subject, cortex = {}, {}
    for key, map_id in newest.items():
        array, meta = store.load_map(map_id)
        sha = meta["parameters"].get("cortex_sha256")
        cortex.setdefault(sha, key)
        by_subject.setdefault(key.rpartition("/")[0], []).append(array)
    if len(cortex) != 1:
        raise ValueError(f"{store.path}: the maps '{name}' lie on {len(cortex)} different cortex meshes (sessions "
                         f"{', '.join(cortex.values())}); a group map needs one common template surface")
    (sha, first), = cortex.items()
    recorded = store.cortex(first)
    path = recorded[0] if recorded else None
    out = group_summary(by_subject, floor)
    out.update({"subjects": sorted(by_subject), "sessions": sorted(newest), "cortex_path": path,
                "cortex_sha256": sha, "hotspot_vertex": int(np.argmax(out["mean"])), "floor": floor})
    return out
