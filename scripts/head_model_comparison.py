"""Air vs spherical head model on the demo session and the planted hand-knob cases
(docs/field-accuracy.md, "Effect on maps"). Simulated sessions (corticomap.mapping.simulate, whose
responses follow the air field), mapped with Kendall's tau over the exact field in air and in the
local-sphere model fitted to the fsaverage head, for --quantity magnitude and normal. Prints a
Markdown table: hotspot shift between the models (mm), each model's distance to the planted
hotspot (mm), the hotspot tau of each, and the mean |tau_sphere - tau_air| over the vertices within
30 mm of the planted hotspot.

Run: .venv/bin/python scripts/head_model_comparison.py  (after `make build`; about a minute per case on 2 cores)
"""
import sys
from pathlib import Path

import numpy as np

import corticomap

ROOT = Path(__file__).resolve().parents[1]
CORTEX = ROOT / "meshes" / "fsaverage5_pial_lh.vtp"
HEAD = ROOT / "meshes" / "fsaverage_head.vtp"
COIL = ROOT / "coils" / "MagStim-70.json"
# scripts/demo.sh: hotspot -38,-22,58, 40 pulses, seed 1, noise 0.2; then test_mapping.py's planted
# hand-knob hotspots (seed 3, default noise).
CASES = [("demo", (-38, -22, 58), 1, 0.2)] + [
    (f"knob {k}", p, 3, None)
    for k, p in enumerate([(-38, -22, 58), (-32, -18, 62), (-44, -26, 54), (-36, -28, 60), (-42, -16, 56)])
]


def main():
    v, f, _ = corticomap.io.read_mesh(str(CORTEX))
    hv, hf, _ = corticomap.io.read_mesh(str(HEAD))
    coil = corticomap.Coil.load(str(COIL))
    device = sys.argv[1] if len(sys.argv) > 1 else "auto"
    print("| case | quantity | shift air→sphere (mm) | error air / sphere (mm) | hotspot τ air / sphere "
          "| mean \\|Δτ\\| ≤ 30 mm |")
    print("|---|---|---|---|---|---|")
    for name, p, seed, noise in CASES:
        h = int(np.argmin(((v - np.array(p)) ** 2).sum(1)))
        kw = {} if noise is None else {"noise": noise}
        s = corticomap.mapping.simulate(v, f, hv, hf, coil, h, n=40, seed=seed, **kw)
        near = np.linalg.norm(v - v[h], axis=1) <= 30
        for quantity in ("magnitude", "normal"):
            r = {}
            for model in ("air", "sphere"):
                extra = {"head_model": "sphere", "scalp": hv} if model == "sphere" else {}
                r[model] = corticomap.map(v, f, s.poses, s.responses, coil, stat="kendall", quantity=quantity,
                                          field="exact", device=device, **extra)
            ha, hs = r["air"].hotspots[0], r["sphere"].hotspots[0]
            ta, ts = (np.asarray(next(iter(r[m].maps.values()))) for m in ("air", "sphere"))
            print(f"| {name} | {quantity} | {np.linalg.norm(v[ha.vertex] - v[hs.vertex]):.1f} | "
                  f"{np.linalg.norm(v[ha.vertex] - v[h]):.1f} / {np.linalg.norm(v[hs.vertex] - v[h]):.1f} | "
                  f"{ha.value:.3f} / {hs.value:.3f} | {np.abs(ts - ta)[near].mean():.3f} |", flush=True)


if __name__ == "__main__":
    main()
