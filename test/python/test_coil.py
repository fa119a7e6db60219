"""corticomap.Coil and corticomap.coil: shipped coils of [Matthaeus2008], from_elements round trips,
generator parity with the CLI's output files, and the line-element (SimNIBS point current)
versus exact-segment difference quoted in docs/coil-format.md."""
import json
import pathlib
import subprocess

import numpy as np
import pytest

import corticomap
from cli_support import corticomap_cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
COILS = ROOT / "coils"

# The parameters of scripts/generate-coils.sh.
SHIPPED = {
    "MCF-75.json": ("concentric", dict(layers=3, turns=7, inner_radius=5, outer_radius=32.5, layer_spacing=6)),
    "MCF-B65.json": ("figure8", dict(turns=10, inner_radius=17.5, outer_radius=37.5, separation=65)),
    "MagStim-70.json": ("figure8", dict(turns=9, inner_radius=26, outer_radius=44, separation=90)),
    "MC-B70.json": ("angled_figure8", dict(turns=10, inner_radius=5, outer_radius=25, separation=50,
                                           inclination=14.5, points_per_turn=128)),
}


def generate(kind, params):
    return getattr(corticomap.coil, kind)(**params)


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_shipped_coils_load_and_cite_the_thesis(name):
    coil = corticomap.Coil.load(str(COILS / name))
    assert "section 4.4.2" in coil.source
    info = coil.info()
    assert info.segments + info.rings > 0
    # windings at z <= 0 (coil frame: +z into the head)
    assert info.bbox_max[2] <= 0.0 and info.to_dict()["bbox_mm"]["max"][2] <= 0.0


def test_shipped_ring_coils_match_the_thesis_numbers():
    mcf75 = corticomap.Coil.load(str(COILS / "MCF-75.json")).rings
    assert mcf75.shape == (21, 8)
    np.testing.assert_allclose(np.unique(mcf75[:, 6]), np.linspace(5, 32.5, 7), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(np.unique(mcf75[:, 2]), [-12, -6, 0])
    for name, (n, r0, r1, sep) in {"MCF-B65.json": (10, 17.5, 37.5, 65), "MagStim-70.json": (9, 26, 44, 90)}.items():
        rings = corticomap.Coil.load(str(COILS / name)).rings
        assert rings.shape == (2 * n, 8)
        np.testing.assert_allclose(np.unique(np.abs(rings[:, 0])), [sep / 2], atol=1e-12)
        np.testing.assert_allclose(np.unique(rings[:, 6]), np.linspace(r0, r1, n), atol=1e-12)
        # Opposite sense: normal z times weight has the sign of x (right wing counter-clockwise).
        np.testing.assert_array_equal(np.sign(rings[:, 5] * rings[:, 7]), np.sign(rings[:, 0]))


def test_mc_b70_wings_are_inclined_by_14_5_degrees():
    seg = corticomap.Coil.load(str(COILS / "MC-B70.json")).segments
    pts = np.concatenate([seg[:, 0:3], seg[:, 3:6]])
    d = np.abs(pts[:, 0]) - 25.0
    outer = d > 1e-9
    angles = np.degrees(np.arctan2(-pts[outer, 2], d[outer]))
    np.testing.assert_allclose(angles, 14.5, atol=1e-9)
    assert np.all(pts[~outer, 2] == 0)


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_python_generators_reproduce_the_cli_output_files(name):
    kind, params = SHIPPED[name]
    ours = generate(kind, params)
    shipped = corticomap.Coil.load(str(COILS / name))
    for attr in ("segments", "rings", "dipoles"):
        np.testing.assert_array_equal(getattr(ours, attr), getattr(shipped, attr), err_msg=attr)


def test_generator_parity_with_a_fresh_cli_run(tmp_path):
    cli = corticomap_cli("coil generate")
    out = tmp_path / "spiral8.json"
    subprocess.run([cli, "coil", "generate", "--kind", "figure8", "--wing", "spiral", "--turns", "3.5",
                    "--points-per-turn", "40", "--separation", "60", "--layers", "2", "--out", str(out)], check=True)
    ours = corticomap.coil.figure8(wing="spiral", turns=3.5, points_per_turn=40, separation=60, layers=2)
    np.testing.assert_array_equal(ours.segments, corticomap.Coil.load(str(out)).segments)
    assert ours.source == corticomap.Coil.load(str(out)).source


def test_from_elements_round_trip(tmp_path):
    rng = np.random.default_rng(7)
    segments = rng.normal(size=(5, 7)) * 30
    rings = np.column_stack([rng.normal(size=(3, 3)), [[0, 0, 1], [0, 0.6, 0.8], [1, 0, 0]], [5, 10, 20], [1, -2, 3]])
    dipoles = np.column_stack([rng.normal(size=(4, 3)) * 50, rng.normal(size=(4, 3)) * 1e-5])
    coil = corticomap.Coil.from_elements(segments=segments, rings=rings, dipoles=dipoles, name="random",
                                         source="test", didt_max=1.5e8)
    np.testing.assert_array_equal(coil.segments, segments)
    assert not coil.segments.flags.writeable
    path = tmp_path / "random.json"
    coil.save(str(path))
    back = corticomap.Coil.load(str(path))
    for attr in ("segments", "rings", "dipoles"):
        np.testing.assert_array_equal(getattr(back, attr), getattr(coil, attr), err_msg=attr)
    assert (back.name, back.source, back.didt_max) == ("random", "test", 1.5e8)
    # Dipoles alone also go through SimNIBS .ccd (positions in metres there).
    only = corticomap.Coil.from_elements(dipoles=dipoles, didt_max=1.5e8)
    only.save(str(tmp_path / "d.ccd"))
    ccd = corticomap.Coil.load(str(tmp_path / "d.ccd"))
    np.testing.assert_allclose(ccd.dipoles, dipoles, rtol=1e-15, atol=1e-13)
    assert ccd.didt_max == pytest.approx(1.5e8, rel=1e-15)
    with pytest.raises(ValueError, match="no elements"):  # issue 10: empty coils are rejected
        corticomap.Coil.from_elements()


def test_bad_input_is_value_error(tmp_path):
    with pytest.raises(ValueError, match=r"segments must have shape \(n, 7\)"):
        corticomap.Coil.from_elements(segments=np.zeros((2, 6)))
    with pytest.raises(ValueError, match="radius"):
        corticomap.Coil.from_elements(rings=np.array([[0, 0, 0, 0, 0, 1, -1.0, 1]]))
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"format": "corticomap-coil", "version": 1,
                               "elements": [{"type": "ring", "centre": [0, 0], "normal": [0, 0, 1], "radius": 1}]}))
    with pytest.raises(ValueError, match=r"bad.json: element 0 \(ring\), key 'centre'"):
        corticomap.Coil.load(str(bad))
    ccd = tmp_path / "bad.ccd"
    ccd.write_text("# header\n1\n# comment\n0 0 0 1 2\n")
    with pytest.raises(ValueError, match="bad.ccd:4:"):
        corticomap.Coil.load(str(ccd))
    with pytest.raises(ValueError, match="turns"):
        corticomap.coil.concentric(turns=0)


def segment_integral(a, b, r):
    """Exact integral of dl / |r - l| over the straight segment a -> b (mm, mu0/4pi left out)."""
    length = np.linalg.norm(b - a)
    ra, rb = np.linalg.norm(r - a, axis=-1), np.linalg.norm(r - b, axis=-1)
    return np.log((ra + rb + length) / (ra + rb - length))[..., None] * (b - a) / length


def test_line_element_point_current_vs_exact_segment():
    """SimNIBS sums a line element (p, v) as v / |r - p|; we integrate the segment p -+ v/2.
    The relative difference is P2(cos theta) (L/R)^2 / 12: (L/R)^2/12 along the element,
    -(L/R)^2/24 broadside. Measured here for L/R = 0.1 and 0.02 (and quoted in the docs)."""
    p, v = np.array([1.0, -2.0, 3.0]), np.array([0.0, 0.0, 2.0])
    length = np.linalg.norm(v)
    for ratio in (0.1, 0.02):
        distance = length / ratio
        for direction, p2 in (([0, 0, 1], 1.0), ([1, 0, 0], -0.5), ([0.6, 0, 0.8], 0.5 * (3 * 0.64 - 1))):
            r = p + distance * np.asarray(direction, float)
            exact = segment_integral(p - v / 2, p + v / 2, r)
            point = v / np.linalg.norm(r - p)
            rel = (exact[2] - point[2]) / point[2]
            np.testing.assert_allclose(rel, p2 * ratio ** 2 / 12, rtol=0.01)
