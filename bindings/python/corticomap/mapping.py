"""Motor-cortex mapping (corticomap.mapping <-> lib/mapping), the package's main job.

map(vertices, faces, poses, responses, coil, stat="kendall", quantity="magnitude", field="grid",
    response_kind="amplitude", device="auto", muscles=None, didt=None, normals=None,
    grid_spacing=1.5, field_summary=False, no_response_value=111, artificial_zeros=0,
    artificial_radius=60, permutations=0, bootstrap=0, seed=1, confidence=0.95, metric_fraction=0.5) -> dict with
  maps:      {"<muscle>_<stat>": (n_vertices,) array, and per layer "<muscle>_<stat>_<parameter>" (r2-* fits),
             "<muscle>_<stat>_pfwe" (permutations), "<muscle>_<stat>_region95" (bootstrap mask)}
  hotspots:  [the summary JSON's "maps" entries: {"muscle", "stat", "hotspot_vertex", "hotspot_mm", "value",
             "n_max_regions", "metrics", and "parameters_at_hotspot", "permutations", "bootstrap" when computed}]
  timing_s (seconds), grid (nodes, spacing_mm; field="grid"), warnings, device (and field_mean / field_max with field_summary)
  artificial_zeros: {"count", "radius_mm", "value", "poses"} (thesis 4.5.3.1-2: sites far from the
             stimulated region with response 0, or no_response_value for threshold data)
poses (n, 4, 4) ^M T_C (coil -> mesh, mm); responses (n,) or (n, m); stat a name, "all" or a list.
Same names and defaults as `corticomap map`.
"""
import numpy as np

from ._corticomap import mapping as _mapping

read_stimuli = _mapping.read_stimuli
write_stimuli = _mapping.write_stimuli
check_stimuli = _mapping.check_stimuli
benchmark = _mapping.benchmark


def field_matrix(vertices, normals, poses, coil, didt=None, quantity="magnitude", field="exact", grid_spacing=1.5):
    """x_i(p) of a session: (n_vertices, n_pulses), CPU double (see lib/mapping/field_matrix.h)."""
    return _mapping.field_matrix(np.asarray(vertices, dtype=float), np.asarray(normals, dtype=float),
                                 np.asarray(poses, dtype=float), coil, list(didt if didt is not None else []),
                                 quantity, field, grid_spacing)


def map(vertices, faces, poses, responses, coil, stat="kendall", quantity="magnitude", field="grid",  # noqa: A001
        response_kind="amplitude", device="auto", muscles=None, didt=None, normals=None, grid_spacing=1.5,
        field_summary=False, **options):
    """options: no_response_value, artificial_zeros, artificial_radius, permutations, bootstrap, seed, confidence,
    metric_fraction (defaults from the C++ MapOptions; docs/mapping.md)."""
    stats = [stat] if isinstance(stat, str) else list(stat)
    return _mapping.map(np.asarray(vertices, dtype=float), np.asarray(faces),
                        np.asarray(poses, dtype=float), np.asarray(responses, dtype=float), coil, stats, quantity,
                        field, response_kind, device, list(muscles or []), list(didt if didt is not None else []),
                        None if normals is None else np.asarray(normals, dtype=float), grid_spacing, field_summary,
                        **options)


def simulate(cortex_vertices, cortex_faces, scalp_vertices, scalp_faces, coil, hotspot_vertex, n=40, seed=1,
             noise=0.2, spread=20.0, yaw_jitter=10.0, muscle="APB", didt=1e6):
    """A synthetic session (see `corticomap simulate mapping`): dict(poses, didt, muscles, responses)."""
    return _mapping.simulate(np.asarray(cortex_vertices, dtype=float), np.asarray(cortex_faces),
                             np.asarray(scalp_vertices, dtype=float), np.asarray(scalp_faces), coil,
                             int(hotspot_vertex), int(n), int(seed), float(noise), float(spread), float(yaw_jitter),
                             muscle, float(didt))


__all__ = ["map", "simulate", "read_stimuli", "write_stimuli", "check_stimuli", "field_matrix", "benchmark"]
