#!/usr/bin/env python3
"""Closed-loop simulated mapping study (issue 14 item 4; docs/mapping.md, "Adaptive next site").

Each subject is `corticomap simulate mapping`'s model with a planted hotspot h on fsaverage5 (left pial,
the sample anatomy of scripts/setup-anatomy.py, fsaverage head): the response to a pulse is
    y = mep_max / (1 + exp(-(x(h) - x50) / slope)) * exp(noise * N(0, 1)),
x(h) the |E| (V/m) at h, with x50 and slope those of the subject's simulated session (mapping.simulate,
n = 100 pulses around h: x50 = median of x_i(h), slope = IQR / 4; the script checks that its model
reproduces simulate's noiseless responses). The candidate poses are one `plan grid` on the head above
the hand knob (spacing 6 mm, extent 4 each way: 81 sites) at three yaws (0, 45, 90 deg: 243 poses),
the same for every subject. A session starts with 3 pulses at random candidates and then adds one pulse
at a time, chosen by
  adaptive: corticomap's next-site criterion (mapping.leading_vertices + mapping.site_concordance +
            mapping.visited_sites, i.e. the lowest field-order concordance of the map's 32 best vertices
            among the sites not stimulated yet; mapping/next_site.h; --revisit drops the visited rule),
  random:   a uniformly random candidate not used yet,
  grid:     the 81 sites of the 45-degree grid in row order (snake), then again;
after each pulse the Kendall tau map over the cortex patch (vertices within 40 mm of the hand knob,
exact fields, corticomap.stats.kendall_tau_b) gives the hotspot, and its error is the distance (mm) to h.
Reported: the pulses needed until the error stays <= 5 mm up to the budget (median, IQR, over the subjects).
Deterministic for --seed. Run (niced on a shared machine):
    nice -n 19 .venv/bin/python scripts/adaptive_mapping_study.py --subjects 50 --budget 60 \
        --json out/adaptive_study.json --plot docs/adaptive_mapping.png
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys
import time

import numpy as np

import corticomap

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"
COIL = ROOT / "coils" / "MagStim-70.json"
HAND_KNOB = np.array([-38.0, -22.0, 58.0])
STRATEGIES = ("adaptive", "random", "grid")
THRESHOLD_MM = 5.0


def setup(patch_radius=40.0, hotspot_radius=20.0, spacing=6.0, extent=4, yaws=(0.0, 45.0, 90.0)):
    """The anatomy, the candidate poses (several yaws of one grid) and the patch field matrix (V x P)."""
    v, f, normals = corticomap.io.read_mesh(str(CORTEX))
    hv, hf, _ = corticomap.io.read_mesh(str(HEAD))
    coil = corticomap.Coil.load(str(COIL))
    head = corticomap.headsurface.HeadSurface.load(str(HEAD))
    grids = [corticomap.planning.grid(head, HAND_KNOB, yaw=y, spacing=(spacing, spacing), extent=(extent,) * 4)
             for y in yaws]
    poses = np.array([t["pose"] for g in grids for t in g.to_dict()["targets"]], dtype=float)
    n_sites = len(poses) // len(yaws)
    d = np.linalg.norm(v - HAND_KNOB, axis=1)
    patch = np.flatnonzero(d <= patch_radius)
    X = corticomap.mapping.field_matrix(v[patch], normals[patch], poses, coil, field="exact")
    hotspot_pool = np.flatnonzero(d[patch] <= hotspot_radius)  # indices into the patch
    return dict(v=v, f=f, hv=hv, hf=hf, coil=coil, poses=poses, patch=patch, X=X, pool=hotspot_pool,
                n_sites=n_sites, yaws=list(yaws))


def response_model(a, h_patch, seed):
    """x50 and slope of simulate mapping's session for hotspot h (n = 100), checked against its noiseless
    responses."""
    v, coil = a["v"], a["coil"]
    h = int(a["patch"][h_patch])
    s = corticomap.mapping.simulate(v, a["f"], a["hv"], a["hf"], coil, h, n=100, seed=seed, noise=0.0)
    x = np.array([np.linalg.norm(corticomap.efield(coil, v[h][None, :], p, device="cpu")[0]) for p in s.poses])
    x50 = float(np.quantile(x, 0.5))
    slope = max(1e-12, float(np.quantile(x, 0.75) - np.quantile(x, 0.25)) / 4)
    mep_max = 2.0
    y = mep_max / (1 + np.exp(-(x - x50) / slope))
    if not np.allclose(y, s.responses[:, 0], rtol=1e-9, atol=1e-12):
        raise RuntimeError("the study's response model differs from simulate mapping's")
    return dict(x50=x50, slope=slope, mep_max=mep_max, noise=0.2)


def grid_order(n_sites, yaw_index, n_rows):
    """The sites of one yaw's grid in snake row order (targets are row-major, rows of n_rows columns)."""
    rows = [list(range(r * n_rows, (r + 1) * n_rows)) for r in range(n_sites // n_rows)]
    order = [i for k, row in enumerate(rows) for i in (row if k % 2 == 0 else row[::-1])]
    return [yaw_index * n_sites + i for i in order]


def run_session(a, h_patch, model, strategy, budget, seed, n_start=3, leading=32, revisit=False):
    """Hotspot error (mm) after each pulse count n = n_start..budget."""
    X, v, patch = a["X"], a["v"], a["patch"]
    P = X.shape[1]
    rng_start = np.random.default_rng([seed, 0])  # the same first pulses for every strategy
    rng_resp = np.random.default_rng([seed, 1])  # response noise per pulse, in pulse order
    rng_pick = np.random.default_rng([seed, 2])
    chosen = list(rng_start.choice(P, size=n_start, replace=False))
    noise = rng_resp.standard_normal(budget)
    x_h = X[h_patch]

    def y_of(idx):
        x = x_h[idx]
        mep = model["mep_max"] / (1 + np.exp(-(x - model["x50"]) / model["slope"]))
        return mep * np.exp(model["noise"] * noise[: len(idx)])

    n_rows = int(round(np.sqrt(a["n_sites"])))
    fixed = grid_order(a["n_sites"], a["yaws"].index(45.0), n_rows)
    errors = []
    while True:
        y = y_of(np.array(chosen))
        tau = corticomap.stats.kendall_tau_b(X[:, chosen], y, device="cpu")
        best = int(np.argmax(tau))  # ties: lowest index, as find_hotspot
        errors.append(float(np.linalg.norm(v[patch[best]] - v[patch[h_patch]])))
        if len(chosen) >= budget:
            return errors
        if strategy == "adaptive":
            lead = np.asarray(corticomap.mapping.leading_vertices(tau, leading))
            c = np.asarray(corticomap.mapping.site_concordance(X[np.ix_(lead, chosen)], X[lead]))
            if revisit:
                nxt = int(np.argmin(c))  # ties: lowest index, as best_sites
            else:  # next_site's rule: candidates already stimulated rank after all others
                visited = corticomap.mapping.visited_sites(a["poses"], a["poses"][chosen])
                nxt = int(np.argmin(np.where(visited, np.inf, c)))
        elif strategy == "random":
            unused = np.setdiff1d(np.arange(P), chosen)
            nxt = int(rng_pick.choice(unused))
        else:
            nxt = fixed[(len(chosen) - n_start) % len(fixed)]
        chosen.append(nxt)


def pulses_needed(errors, n_start, threshold=THRESHOLD_MM):
    """Smallest n such that the error stays <= threshold from n to the budget; None when the last is above."""
    e = np.asarray(errors)
    if e[-1] > threshold:
        return None
    above = np.flatnonzero(e > threshold)
    return n_start + (int(above[-1]) + 1 if len(above) else 0)


def summarise(needed, budget):
    vals = np.array([budget + 1 if n is None else n for n in needed], dtype=float)
    q1, med, q3 = np.percentile(vals, [25, 50, 75])
    return dict(median=float(med), q1=float(q1), q3=float(q3), not_reached=int(sum(n is None for n in needed)),
                n=len(needed))


def study(n_subjects, budget, seed, n_start=3, leading=32, progress=True, revisit=False):
    a = setup()
    rng = np.random.default_rng(seed)
    hotspots = rng.choice(a["pool"], size=n_subjects, replace=False)
    out = dict(subjects=[], budget=budget, n_start=n_start, seed=seed, leading=leading, revisit=revisit,
               n_candidates=int(a["X"].shape[1]), n_patch_vertices=int(len(a["patch"])))
    for k, h in enumerate(hotspots):
        model = response_model(a, int(h), seed=seed * 1000 + k)
        rec = dict(hotspot_vertex=int(a["patch"][h]), errors={}, needed={})
        for s in STRATEGIES:
            e = run_session(a, int(h), model, s, budget, seed * 1000 + k, n_start=n_start, leading=leading,
                            revisit=revisit)
            rec["errors"][s] = e
            rec["needed"][s] = pulses_needed(e, n_start)
        out["subjects"].append(rec)
        if progress:
            print(f"subject {k + 1}/{n_subjects}: vertex {rec['hotspot_vertex']} needed {rec['needed']}",
                  file=sys.stderr, flush=True)
    out["summary"] = {s: summarise([r["needed"][s] for r in out["subjects"]], budget) for s in STRATEGIES}
    return out


def table(out):
    b = out["budget"]
    lines = ["| strategy | median pulses to stay <= 5 mm | IQR | not reached by " + str(b) + " |",
             "|---|---|---|---|"]
    for s in STRATEGIES:
        m = out["summary"][s]

        def fmt(x):
            return f"> {b}" if x > b else f"{x:g}"
        lines.append(f"| {s} | {fmt(m['median'])} | {fmt(m['q1'])}-{fmt(m['q3'])} | {m['not_reached']} of {m['n']} |")
    ra, rr = out["summary"]["adaptive"]["median"], out["summary"]["random"]["median"]
    lines.append("")
    lines.append(f"adaptive / random median: {ra / rr:.2f} (acceptance: <= 0.60)")
    return "\n".join(lines)


def plot(out, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n0, b = out["n_start"], out["budget"]
    n = np.arange(n0, b + 1)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for s, c in zip(STRATEGIES, ("C0", "C1", "C2")):
        e = np.array([r["errors"][s] for r in out["subjects"]])
        ax[0].plot(n, np.median(e, 0), c, label=f"{s} (median)")
        ax[0].fill_between(n, np.percentile(e, 25, 0), np.percentile(e, 75, 0), color=c, alpha=0.15)
        reached = np.array([(np.inf if r["needed"][s] is None else r["needed"][s]) for r in out["subjects"]])
        ax[1].plot(n, [(reached <= k).mean() for k in n], c, label=s)
    ax[0].axhline(THRESHOLD_MM, color="k", lw=0.8, ls="--")
    ax[0].set(xlabel="pulses", ylabel="hotspot error (mm)", title="error after n pulses (median, IQR)")
    ax[1].set(xlabel="pulses", ylabel="share of subjects", title="error stays <= 5 mm from n on")
    for x in ax:
        x.legend()
        x.grid(alpha=0.3)
    fig.suptitle(f"closed-loop mapping, {len(out['subjects'])} simulated subjects (fsaverage5, MagStim-70)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--subjects", type=int, default=50)
    p.add_argument("--budget", type=int, default=60)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--leading", type=int, default=32)
    p.add_argument("--revisit", action="store_true",
                   help="adaptive without next-site's visited rule (may choose a stimulated site again)")
    p.add_argument("--json", help="write every subject's error curves here")
    p.add_argument("--plot", help="PNG of the error curves")
    args = p.parse_args(argv)
    t0 = time.time()
    out = study(args.subjects, args.budget, args.seed, leading=args.leading, revisit=args.revisit)
    out["seconds"] = time.time() - t0
    out["load_average"] = os.getloadavg()
    print(table(out))
    print(f"\n{args.subjects} subjects, budget {args.budget}, seed {args.seed}: {out['seconds']:.0f} s, "
          f"load average {out['load_average'][0]:.1f}")
    if args.json:
        pathlib.Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(args.json).write_text(json.dumps(out))
    if args.plot:
        plot(out, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
