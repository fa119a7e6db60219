"""corticomap.bench_suite (make bench): the summary statistics against NumPy, the key classification,
the generated-section rewrite, and one short interleaved run of the planning part."""
import numpy as np
import pytest

from corticomap import bench_suite


def test_summary_matches_numpy():
    rng = np.random.default_rng(4)
    for n in (1, 2, 5, 8):
        x = rng.lognormal(size=n)
        s = bench_suite.summarise(x)
        assert s["median"] == pytest.approx(np.median(x), rel=1e-12)
        assert (s["min"], s["max"]) == (x.min(), x.max())
        q1, q3 = np.percentile(x, [25, 75])  # linear interpolation = the 'inclusive' quantile method
        assert s["q1"] == pytest.approx(q1, rel=1e-12) and s["q3"] == pytest.approx(q3, rel=1e-12)
        assert s["rel_spread"] == pytest.approx((x.max() - x.min()) / np.median(x), rel=1e-12)
        assert s["runs"] == list(x)


def test_timing_keys_and_case_keys():
    for k in ("tau_full_cortex_s_opencl_grid", "segment_points_per_s_numpy", "coc_optimal_path_ms", "peak_rss_mb",
              "grid_tabulation_s", "ik_solves_per_s", "ring_fraction_of_bound_opencl", "machine_triad_gb_s",
              "dipole_bound_per_s_opencl"):
        assert bench_suite.is_timing(k), k
    for k in ("n_segments", "n_vertices", "A", "M", "edges", "coc_value_deg", "mean_layer_size"):
        assert not bench_suite.is_timing(k), k


def test_reproduced_tests_each_median_against_the_other_runs_range():
    def run(values):  # {key: list of repeats} as a result of run_suite
        fig = {k: bench_suite.summarise(v) for k, v in values.items() if not k.endswith("_vs_numpy")}
        rat = {k: bench_suite.summarise(v) for k, v in values.items() if k.endswith("_vs_numpy")}
        return {"figures": fig, "ratios": rat}

    earlier = run({"a_s": [1.0, 1.2, 1.1], "b_per_s": [5, 6, 7], "c_vs_numpy": [20, 30, 25], "only_here_s": [1]})
    later = run({"a_s": [1.19, 1.2, 1.21], "b_per_s": [7.5, 8, 9], "c_vs_numpy": [19, 19.5, 40]})
    r = bench_suite.reproduced(earlier, later)
    assert r["inside"] == ["a_s"]  # 1.2 in [1.0, 1.2]; only_here_s is in one run only
    assert r["outside"] == [("b_per_s", 8.0, 5.0, 7.0), ("c_vs_numpy", 19.5, 20.0, 30.0)]


def test_section_rewrite_needs_its_markers(tmp_path):
    doc = tmp_path / "b.md"
    doc.write_text(f"head\n{bench_suite.BEGIN}\nold\n{bench_suite.END}\ntail\n")
    bench_suite.replace_section(str(doc), "new table")
    assert doc.read_text() == f"head\n{bench_suite.BEGIN}\nnew table\n{bench_suite.END}\ntail\n"
    doc.write_text("no markers\n")
    with pytest.raises(ValueError, match="expected the markers"):
        bench_suite.replace_section(str(doc), "x")
    assert doc.read_text() == "no markers\n"


def test_short_run_of_the_planning_part():
    r = bench_suite.run_suite(repeats=2, parts=["plan"])
    assert r["repeats"] == 2 and r["machine"]["cores"] >= 1 and len(r["load_average_before"]) == 3
    f = r["figures"]["rjm_optimal_path_ms"]
    assert len(f["runs"]) == 2 and f["min"] <= f["median"] <= f["max"] and f["min"] > 0
    assert r["case"]["n"] == 25  # the thesis case: 25 poses
    text = bench_suite.markdown(r, "python -m corticomap.bench all --parts plan --repeats 2")
    assert "`rjm_optimal_path_ms`" in text and r["machine"]["cpu"] in text
    with pytest.raises(ValueError, match="repeats 0"):
        bench_suite.run_suite(repeats=0)
    with pytest.raises(ValueError, match="unknown benchmark part"):
        bench_suite.run_suite(parts=["feild"])


# The cost model's counts as docs/benchmarks.md states them: multiplies + FMAs, square roots, divisions and
# bytes per element * point (the ring's are counted on the benchmark's points: checked against the documented
# values to 2 %).
DOCUMENTED_COSTS = {"dipole": (13, 1, 1, 0), "ring": (70.6, 7.75, 7, 0), "segment": (12 + 3 / 128, 1 + 1 / 128, 1, 0),
                    "grid": (57, 0, 1, 152)}


def test_machine_bounds_follow_the_documented_cost_model():
    import json
    import subprocess

    from cli_support import corticomap_cli

    r = subprocess.run([corticomap_cli("bench"), "bench", "machine", "--json"], capture_output=True, text=True,
                       timeout=600)
    if r.returncode == 2 and "no OpenCL device" in r.stderr:
        pytest.skip("no OpenCL device")
    assert r.returncode == 0, r.stderr
    f = json.loads(r.stdout)
    fma = f["machine_fma_gflop_s"] * 1e9 / 2
    sqrt, div, pairs = f["machine_sqrt_per_s"], f["machine_div_per_s"], f["machine_sqrt_div_per_s"]
    bw = f["machine_triad_gb_s"] * 1e9
    assert fma > 0 and sqrt > 0 and div > 0 and pairs > 0 and bw > 0
    for name, documented in DOCUMENTED_COSTS.items():
        counts = (f[f"{name}_fma_ops"], f[f"{name}_sqrt"], f[f"{name}_div"], f[f"{name}_bytes"])
        assert counts == pytest.approx(documented, rel=0.02 if name == "ring" else 1e-12)
        n_fma, n_sqrt, n_div, nbytes = counts
        # Roofline with three resources [Williams2009]: the slowest one bounds the rate; square roots and
        # divisions pair up at the measured pair rate, the rest go at their own rates.
        n_pairs = min(n_sqrt, n_div)
        t_divider = n_pairs / pairs + (n_sqrt - n_pairs) / sqrt + (n_div - n_pairs) / div
        bound = 1.0 / max(n_fma / fma, t_divider, nbytes / bw)
        assert f[f"{name}_bound_per_s_opencl"] == pytest.approx(bound, rel=1e-12)


def test_previous_run_reports_the_distance_from_the_range_and_its_table():
    def run(values, cpu="X"):
        return {"machine": {"commit": "abc1234", "date": "d", "cpu": cpu},
                "figures": {k: bench_suite.summarise(v) for k, v in values.items()}, "ratios": {}}

    earlier = run({"a_s": [1.0, 1.2, 1.1], "b_per_s": [5, 6, 7], "z_s": [0.0, 0.0, 0.0]})
    later = run({"a_s": [1.19, 1.2, 1.21], "b_per_s": [7.5, 8, 9], "z_s": [1, 1, 1]}, cpu="Y")
    p = bench_suite.previous_run(earlier, later)
    assert p["inside"] == ["a_s"] and not p["same_cpu"] and p["commit"] == "abc1234"
    (kb, mb, lob, hib, db), (kz, mz, _, _, dz) = p["outside"]
    assert (kb, mb, lob, hib) == ("b_per_s", 8.0, 5.0, 7.0) and abs(db - (8.0 / 7.0 - 1)) < 1e-12
    assert kz == "z_s" and mz == 1.0 and dz is None  # a range ending at 0 has no relative distance
    text = "\n".join(bench_suite.previous_run_markdown(p))
    assert "1 of 3 medians" in text and "another CPU: X" in text and "| `b_per_s` | 8 | 5 – 7 | +14.3 % |" in text
    result = {"machine": {"date": "d", "commit": "c", "cpu": "Y", "cores": 2, "opencl_device": "none", "os": "o",
                          "python": "3", "numpy": "2"}, "repeats": 3, "seconds": 1.0,
              "load_average_before": (0, 0, 0), "load_average_after": (0, 0, 0), "ratios": {},
              "figures": later["figures"], "case": {}, "previous": p}
    assert text in bench_suite.markdown(result, "cmd")


def test_previous_run_that_is_not_an_earlier_result_is_exit_2_before_any_benchmark(tmp_path, capsys):
    bad = tmp_path / "prev.json"
    for text in ("{not json", '{"figures": {"a_s": 3}, "ratios": {}}', "[1, 2]"):
        bad.write_text(text)
        assert bench_suite.main(["--previous", str(bad), "--parts", "plan", "--repeats", "1"]) == 2
        err = capsys.readouterr().err
        assert str(bad) in err and "expected the JSON of an earlier --out" in err
    missing = tmp_path / "none.json"
    assert bench_suite.main(["--previous", str(missing), "--repeats", "1"]) == 2
    assert str(missing) in capsys.readouterr().err


def test_map_benchmark_peak_memory_is_that_of_the_call_not_of_the_process():
    """peak_rss_mb of a mapping benchmark is the peak during that call (VmHWM reset at its start): 1.5 GB made
    resident and freed between two calls must not show in the second (it did when it was ru_maxrss)."""
    import os
    from pathlib import Path

    from corticomap import mapping

    if not os.access("/proc/self/clear_refs", os.W_OK):
        pytest.skip("no /proc/self/clear_refs (not Linux)")
    root = Path(__file__).resolve().parents[2]
    args = [str(root / p) for p in ("meshes/fsaverage5_pial_lh.vtp", "meshes/fsaverage_head.vtp",
                                    "coils/MagStim-70.json")]
    first = mapping.benchmark(*args, cpu=False, large_n=False, uncertainty=False)["peak_rss_mb"]
    big = np.ones(int(1.5e9) // 8)  # 1.5 GB, every page touched
    resident_mb = big.nbytes / 2**20
    del big
    second = mapping.benchmark(*args, cpu=False, large_n=False, uncertainty=False)["peak_rss_mb"]
    assert 0 < second < first + 0.5 * resident_mb, (first, second)
