"""Group maps: per-vertex summaries of one map (e.g. APB_kendall) across the subjects of a study.

All maps must lie on one common surface. Either every session was mapped on the same template cortex
mesh (equal sha256, e.g. fsaverage5 for every subject, as `study map` records it), or a template is
given (`template=` cortex mesh + `template_sphere=` its registration sphere, e.g. fsaverage's
?h.sphere): a map on another cortex is then resampled onto the template through the sphere
registration recorded with that cortex (`add_session(..., sphere_reg=)`; corticomap/sphere_resample.py,
[Fischl1999]); a map on the template itself is taken as it is.

Each subject counts once: its sessions' maps are averaged first, then the subjects are summarised:
  mean, std (sample standard deviation, ddof = 1; 0 for one subject), n_subjects, and
  hotspot_fraction: the fraction of subjects whose hotspot region contains the vertex, a subject's region
  being the vertices within `floor` (default 0.15, the thesis' colour floor [Matthaeus2008] 4.5.2) of its
  own maximum, value >= max - floor * |max|.
"""
from __future__ import annotations

import os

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


def group_map(store, name, sessions=None, floor=DEFAULT_FLOOR, template=None, template_sphere=None):
    """The group summary of map `name` over the chosen sessions (default: every session holding it; the
    newest map of that name per session). Returns (summary dict as group_summary plus "subjects",
    "sessions", "cortex_path", "cortex_sha256", "hotspot_vertex" = argmax of the mean, "resampled" = the
    sessions carried onto the template by their sphere registration)."""
    if (template is None) != (template_sphere is None):
        raise ValueError("group map: template and template_sphere go together (the template cortex mesh and its "
                         "registration sphere)")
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
    target = None
    if template is not None:
        for path in (template, template_sphere):
            if not os.path.isfile(path):
                raise ValueError(f"{path}: no such file")
        target = _template(template, template_sphere)
    by_subject, cortex, resampled, weights = {}, {}, [], {}
    for key, map_id in newest.items():
        array, meta = store.load_map(map_id)
        sha = meta["parameters"].get("cortex_sha256")
        if target is not None and sha != target["sha256"]:
            array = _onto_template(store, key, array, target, weights)
            resampled.append(key)
            sha = target["sha256"]
        cortex.setdefault(sha, key)
        by_subject.setdefault(key.rpartition("/")[0], []).append(array)
    if len(cortex) != 1:
        raise ValueError(f"{store.path}: the maps '{name}' lie on {len(cortex)} different cortex meshes (sessions "
                         f"{', '.join(cortex.values())}); a group map needs one common template surface (or "
                         "template= and template_sphere= with each cortex's sphere registration)")
    (sha, first), = cortex.items()
    if target is not None:
        path = target["path"]
    else:
        recorded = store.cortex(first)
        path = recorded[0] if recorded else None
    out = group_summary(by_subject, floor)
    out.update({"subjects": sorted(by_subject), "sessions": sorted(newest), "cortex_path": path,
                "cortex_sha256": sha, "hotspot_vertex": int(np.argmax(out["mean"])), "floor": floor,
                "resampled": sorted(resampled)})
    return out


def _template(path, sphere_path):
    from . import io as _io
    from . import study as _study

    v, _, _ = _io.read_mesh(path)
    sv, _, _ = _io.read_mesh(sphere_path)
    if len(sv) != len(v):
        raise ValueError(f"{sphere_path}: {len(sv)} vertices, but the template {path} has {len(v)}")
    return {"path": os.path.abspath(path), "sha256": _study.sha256_file(path), "sphere": sv}


def _onto_template(store, key, array, target, weights):
    """A session's map carried onto the template vertices through its cortex's sphere registration
    (the resampling weights cached per sphere file)."""
    from . import io as _io
    from . import sphere_resample

    sphere = store.sphere_registration(key)
    if sphere is None:
        raise ValueError(f"{store.path}: session '{key}' was mapped on its own cortex, which has no sphere "
                         "registration (add the session with --sphere-reg ?h.sphere.reg)")
    if sphere[1] not in weights:
        sv, sf, _ = _io.read_mesh(sphere[0])
        if len(sv) != len(array):
            raise ValueError(f"{sphere[0]}: {len(sv)} vertices, but the map of session '{key}' has {len(array)}")
        weights[sphere[1]] = (sf, *sphere_resample.resample_weights(sv, sf, target["sphere"]))
    return sphere_resample.apply_weights(array, *weights[sphere[1]])
