"""corticomap-view (apps/viewer, docs/viewer.md): headless screenshots of a map made here by the
CLI (simulate mapping + map), checked pixel by pixel; the interactive window under Xvfb driven
by --script key presses; bad input (exit 2, with the list of what is available).

The fixture plants the hotspot at (-60, -20, 30) mm, on a gyral crown of fsaverage5's left
hemisphere that the lateral camera sees (the thesis-like default hotspot (-38, -22, 58) lies on
the wall of the central sulcus, hidden in a lateral view). Its response table gets a second
muscle, ADM = the APB responses in reverse pulse order, so muscle switching has two muscles."""

import colorsys
import csv
import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("CORTICOMAP_CLI", str(ROOT / "build" / "bin" / "corticomap"))
VIEW = os.environ.get("CORTICOMAP_VIEW", str(ROOT / "build" / "bin" / "corticomap-view"))
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"
COIL = ROOT / "coils" / "MagStim-70.json"
W, H = 900, 560
TOP_HUE = 2.0 / 3.0  # the lookup table runs from hue 0 (red, floor) to 2/3 (blue, best value)

pytestmark = pytest.mark.skipif(
    not (os.path.exists(CLI) and os.path.exists(VIEW) and CORTEX.exists() and shutil.which("xvfb-run")),
    reason="needs build/bin/corticomap, corticomap-view, meshes/ and xvfb-run",
)


def headless_env():
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # the viewer then runs itself under xvfb-run
    return env


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    d = tmp_path_factory.mktemp("viewer")
    stim1 = d / "apb.csv"
    subprocess.run(
        [
            CLI,
            "simulate",
            "mapping",
            "--cortex",
            str(CORTEX),
            "--scalp",
            str(HEAD),
            "--coil",
            str(COIL),
            "--hotspot-mm=-60,-20,30",
            "--n",
            "40",
            "--seed",
            "1",
            "--out",
            str(stim1),
        ],
        check=True,
        capture_output=True,
    )
    rows = list(csv.reader(open(stim1)))
    assert rows[0][-1] == "APB"
    stim = d / "stim.csv"
    with open(stim, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows[0] + ["ADM"])
        for r, reverse in zip(rows[1:], rows[:0:-1]):
            w.writerow(r + [reverse[-1]])
    subprocess.run(
        [
            CLI,
            "map",
            "--cortex",
            str(CORTEX),
            "--stimuli",
            str(stim),
            "--coil",
            str(COIL),
            "--stat",
            "all",
            "--out",
            str(d / "map.vtp"),
            "--summary",
            str(d / "s.json"),
        ],
        check=True,
        capture_output=True,
    )
    return d


def view(demo, *args, check=True):
    r = subprocess.run(
        [VIEW, str(demo / "map.vtp"), *map(str, args)], capture_output=True, text=True, env=headless_env(), timeout=120
    )
    if check:
        assert r.returncode == 0, r.stderr
    return r


def shot(demo, name, *args, hotspot_visible=True, size=f"{W}x{H}"):
    out = demo / f"{name}.png"
    r = view(demo, "--summary", demo / "s.json", "--size", size, "--screenshot", out, "--print-hotspot-pixel", *args)
    line = [l for l in r.stdout.splitlines() if l.startswith("hotspot_pixel")][0].split()
    pixel = (int(line[1]), int(line[2]))
    if hotspot_visible:
        assert line[5:7] == ["visible", "1"], line
    return load(out), pixel, r


def load(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(float) / 255.0


def hsv(img):
    """H, S, V in [0, 1] per pixel (the colorsys formulas, vectorised)."""
    mx, mn = img.max(axis=-1), img.min(axis=-1)
    d = np.where(mx > mn, mx - mn, 1.0)
    r, g, b = (img[..., k] for k in range(3))
    h = np.where(mx == r, (g - b) / d, np.where(mx == g, 2.0 + (b - r) / d, 4.0 + (r - g) / d))
    h = np.where(mx > mn, (h / 6.0) % 1.0, 0.0)
    s = np.where(mx > 0, (mx - mn) / np.where(mx > 0, mx, 1.0), 0.0)
    return np.stack([h, s, mx], axis=-1)


def body_mask(img):
    """Where the 3D view is: below the title line, left of the map's scalar bar (x > 0.91 W)."""
    m = np.zeros(img.shape[:2], bool)
    m[40:, : int(0.88 * img.shape[1])] = True
    return m


def top_coloured(img):
    """Pixels in the upper 10 % of the colour range (hue 0.6 .. 2/3), any shading."""
    h = hsv(img)
    return (h[..., 0] > 0.6) & (h[..., 0] < 0.7) & (h[..., 1] > 0.8) & (h[..., 2] > 0.1) & body_mask(img)


def test_hsv_matches_colorsys():
    rgb = np.random.default_rng(3).random((50, 3))
    rgb[:5] = [[1, 0, 0], [0, 0, 1], [0.5, 0.5, 0.5], [0, 0, 0], [0, 0.2, 0.2]]
    np.testing.assert_allclose(hsv(rgb[None])[0], [colorsys.rgb_to_hsv(*c) for c in rgb], rtol=0, atol=1e-12)


def test_screenshot_has_the_requested_size_and_cortex_share(demo):
    img, _, _ = shot(demo, "lateral", "--array", "APB_kendall")
    assert img.shape == (H, W, 3)
    body = body_mask(img)
    covered = (np.abs(img - 1.0).max(axis=-1) > 0.02) & body  # white background
    # Measured: 0.3662 of the 3D area for the lateral view of fsaverage5's left pial surface
    # (same for every array: colours change, the silhouette does not).
    assert 0.355 < covered.sum() / body.sum() < 0.378
    img2, _, _ = shot(demo, "size2", "--array", "APB_kendall", size="640x400")
    assert img2.shape == (400, 640, 3)


@pytest.mark.parametrize("array", ["APB_kendall", "APB_pearson", "APB_nmi", "APB_ratio", "APB_cog", "ADM_kendall"])
def test_hotspot_carries_the_top_colour_in_the_close_up(demo, array):
    # --camera hotspot looks at the hotspot from outside, its focal point at the view centre. With an
    # odd image size that centre is a pixel centre (display pixel i covers [i, i + 1)), so the pixel
    # there samples the surface at the vertex itself and must carry the top colour (within 0.02 in
    # hue): no half-pixel offset, which for the sharp peaks (nmi, ratio: neighbours 1-2 colour ranges
    # lower 2 mm away) costs up to 0.025 in hue at 0.21 mm per pixel. Every top-coloured pixel lies
    # within 20 px (about 4 mm at the printed mm_per_pixel) of it.
    w, h = W + 1, H + 1
    img, (x, y), r = shot(demo, f"close_{array}", "--array", array, "--camera", "hotspot", size=f"{w}x{h}")
    assert (x, y) == ((w - 1) // 2, (h - 1) // 2)
    line = [l for l in r.stdout.splitlines() if l.startswith("hotspot_pixel")][0].split()
    mm_per_pixel = float(line[line.index("mm_per_pixel") + 1])
    assert 0.05 < mm_per_pixel < 0.5  # the 60 mm close-up box over about 560 pixels
    hue, sat, _ = colorsys.rgb_to_hsv(*img[y, x])
    assert sat > 0.8 and abs(hue - TOP_HUE) < 0.02, (hue, sat)
    yy, xx = np.nonzero(top_coloured(img))
    assert len(xx) > 0 and np.hypot(xx - x, yy - y).max() < 20


@pytest.mark.parametrize("array", ["APB_kendall", "APB_pearson", "APB_cog"])
def test_hotspot_carries_the_top_colour_in_the_lateral_view(demo, array):
    img, (x, y), _ = shot(demo, f"lateral_{array}", "--array", array)
    top = top_coloured(img)
    assert top[y - 1 : y + 2, x - 1 : x + 2].any()
    yy, xx = np.nonzero(top)
    assert np.hypot(xx - x, yy - y).max() < 8  # one region, at the hotspot
    # Away from the hotspot the cortex is grey (below the floor): no colour more than 40 px off.
    yy, xx = np.nonzero((hsv(img)[..., 1] > 0.5) & body_mask(img))
    assert np.hypot(xx - x, yy - y).max() < 40


@pytest.mark.parametrize("array,floor", [("APB_kendall", None), ("APB_pearson", 0.3), ("APB_nmi", None)])
def test_colour_range_is_the_thesis_floor_below_the_maximum(demo, array, floor):
    # [Matthaeus2008] 4.5.2: top colour at the maximum (the summary's hotspot value), bottom 15 % below it.
    summary = json.load(open(demo / "s.json"))
    best = [m for m in summary["maps"] if f"{m['muscle']}_{m['stat']}" == array][0]
    args = ["--array", array] + (["--floor", floor] if floor else [])
    _, _, r = shot(demo, f"range_{array}", *args, size="200x150", hotspot_visible=False)
    line = [l for l in r.stdout.splitlines() if l.startswith("wrote ")][0]
    lo, hi = map(float, line.split("colour range ")[1].split(",")[0].split(" .. "))
    assert f"hotspot vertex {best['hotspot_vertex']}" in line
    # The summary stores the value as float32 (the map's arrays too): relative 1e-7.
    assert hi == pytest.approx(best["value"], rel=1e-7)
    assert lo == pytest.approx(best["value"] * (1 - (floor or 0.15)), rel=1e-7)


def test_cog_colour_range_starts_at_the_minimum(demo):
    _, _, r = shot(demo, "range_cog", "--array", "APB_cog", size="200x150", hotspot_visible=False)
    lo, hi = map(float, r.stdout.split("colour range ")[1].split(",")[0].split(" .. "))
    # CoG maps are normalised distances (0 at the CoG's closest vertex, 1 at the farthest):
    # coloured from 0 to 2 % of that range ([Matthaeus2008] 4.5.2), larger values grey.
    assert lo == 0.0 and hi == pytest.approx(0.02, abs=1e-9)


def test_switching_the_array_or_the_floor_changes_the_image(demo):
    a, _, _ = shot(demo, "sw_kendall", "--array", "APB_kendall")
    b, _, _ = shot(demo, "sw_cog", "--array", "APB_cog")
    c, _, _ = shot(demo, "sw_adm", "--array", "ADM_kendall")
    body = body_mask(a)
    # Measured: 562 pixels change from APB_kendall to ADM_kendall (the small coloured patch moves),
    # 1,597 to APB_cog (whose 2 % CoG range colours a larger patch).
    changed = lambda img: ((np.abs(a - img).max(axis=-1) > 0.1) & body).sum()
    assert changed(b) > 1000 and changed(c) > 300
    # The floor: 0.15 colours only the hotspot's surroundings; 1.0 colours every vertex >= 0.
    coloured = lambda img: ((hsv(img)[..., 1] > 0.5) & body).sum()
    full, _, _ = shot(demo, "floor1", "--array", "APB_kendall", "--floor", "1")
    assert coloured(full) > 50 * coloured(a) > 0


def test_full_scene_with_head_sites_coil_and_picked_chart(demo):
    img, _, r = shot(
        demo,
        "full",
        "--array",
        "APB_kendall",
        "--head",
        HEAD,
        "--stimuli",
        demo / "stim.csv",
        "--coil",
        COIL,
        "--pick",
        4526,
        "--camera",
        "top",
        hotspot_visible=False,
    )
    assert img.shape == (H, W, 3)
    assert "picked vertex 4526" in r.stdout and "chart: 40 pulses" in r.stdout
    # The chart viewport (lower right, grey background 0.96) is drawn.
    chart = img[int(0.56 * H) :, int(0.58 * W) :]
    assert (np.abs(chart - 0.96).max(axis=-1) < 0.01).mean() > 0.3


@pytest.mark.parametrize("vertex", [4526, 100, 7295, 5000])
def test_picked_chart_pairs_reproduce_the_map_value(demo, vertex):
    # The chart's (x_i(p), y_i) (exact field) give the map's statistic at p (SciPy on the pairs
    # against the value the viewer reads from the map, which 'corticomap map' computed with its
    # 1.5 mm field grid). Measured: tau differs by 2/780 at the hotspot (one pair of nearly equal
    # fields swaps), 0 elsewhere; rho by <= 0.0006.
    import scipy.stats

    for array, stat, tol in (
        ("APB_kendall", scipy.stats.kendalltau, 0.004),
        ("APB_pearson", scipy.stats.pearsonr, 0.002),
    ):
        out = demo / f"pick_{array}_{vertex}.csv"
        r = view(
            demo,
            "--stimuli",
            demo / "stim.csv",
            "--coil",
            COIL,
            "--array",
            array,
            "--pick",
            vertex,
            "--pick-csv",
            out,
            "--screenshot",
            demo / "pick.png",
            "--size",
            "320x200",
        )
        value = float(r.stdout.split(f"{array} = ")[1].split(";")[0])
        pairs = np.loadtxt(out, delimiter=",", skiprows=1)
        assert pairs.shape == (40, 2)
        assert abs(stat(pairs[:, 0], pairs[:, 1])[0] - value) <= tol


def test_interactive_window_under_xvfb_with_keys(demo):
    shots = {k: demo / f"key_{k}.png" for k in ("start", "array", "muscle", "toggled", "picked")}
    script = (
        f"shot:{shots['start']} s shot:{shots['array']} m shot:{shots['muscle']} h t o c ] [ - + , . n N "
        f"v r shot:{shots['toggled']} pick:4526 shot:{shots['picked']} x a A M S q"
    )
    r = subprocess.run(
        [
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1280x1024x24",
            VIEW,
            str(demo / "map.vtp"),
            "--summary",
            str(demo / "s.json"),
            "--head",
            str(HEAD),
            "--stimuli",
            str(demo / "stim.csv"),
            "--coil",
            str(COIL),
            "--size",
            "800x500",
            "--array",
            "APB_kendall",
            "--script",
            script,
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert "error" not in r.stderr.lower() and "warning" not in r.stderr.lower(), r.stderr
    assert "script: q" in r.stdout and "picked vertex 4526" in r.stdout
    imgs = {k: load(p) for k, p in shots.items()}
    assert all(i.shape == (500, 800, 3) for i in imgs.values())
    differ = lambda a, b: (np.abs(imgs[a] - imgs[b]).max(axis=-1) > 0.1).mean()
    assert differ("start", "array") > 0.001  # s: APB_kendall -> the next statistic of APB
    assert differ("array", "muscle") > 0.001  # m: APB -> ADM
    assert differ("muscle", "toggled") > 0.01  # head, sites, spheres, coil off; camera
    assert differ("toggled", "picked") > 0.02  # the chart appears


def test_click_picks_the_vertex_under_the_mouse(demo):
    # The hotspot's pixel (projected by the viewer, checked visible) clicked in the interactive
    # window picks the hotspot vertex or one next to it (fsaverage5 edges are ~4 mm long).
    _, (x, y), _ = shot(demo, "click_ref", "--array", "APB_kendall", size="800x500")
    r = subprocess.run(
        [
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1280x1024x24",
            VIEW,
            str(demo / "map.vtp"),
            "--summary",
            str(demo / "s.json"),
            "--size",
            "800x500",
            "--array",
            "APB_kendall",
            "--script",
            f"click:{x},{y} q",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    line = [l for l in r.stdout.splitlines() if l.startswith("picked vertex")][0]
    summary = json.load(open(demo / "s.json"))
    hot = [np.array(m["hotspot_mm"]) for m in summary["maps"] if (m["muscle"], m["stat"]) == ("APB", "kendall")][0]
    picked = np.array([float(c) for c in line.split("(")[1].split(" mm")[0].split(",")])
    assert np.linalg.norm(picked - hot) < 5.0, line


def test_interactive_window_without_display_is_refused(demo):
    r = view(demo, check=False)  # no --screenshot, no --script, no DISPLAY
    assert r.returncode == 1 and "no X display" in r.stderr


def test_missing_array_lists_the_available_ones(demo):
    r = view(demo, "--array", "FDI_kendall", "--screenshot", demo / "x.png", check=False)
    assert r.returncode == 2
    for name in ("APB_kendall", "APB_cog", "ADM_pearson", "ADM_nmi"):
        assert name in r.stderr
    assert not (demo / "x.png").exists()


def test_unreadable_inputs_exit_2_with_what_is_expected(demo, tmp_path):
    bad = tmp_path / "bad.vtp"
    bad.write_text("not a surface")
    r = subprocess.run(
        [VIEW, str(bad), "--screenshot", str(tmp_path / "x.png")],
        capture_output=True,
        text=True,
        env=headless_env(),
        timeout=60,
    )
    assert r.returncode == 2 and "bad.vtp" in r.stderr and "APB_kendall" in r.stderr
    r = view(demo, "--head", tmp_path / "missing.ply", check=False)
    assert r.returncode == 2 and "missing.ply" in r.stderr and ".stl" in r.stderr
    r = view(demo, "--stimuli", tmp_path / "none.csv", check=False)
    assert r.returncode == 2 and "none.csv" in r.stderr
    r = view(demo, "--camera", "sideways", check=False)
    assert r.returncode == 2 and "lateral" in r.stderr
    r = view(demo, "--script", "a bogus q", check=False)
    assert r.returncode == 2 and "bogus" in r.stderr
