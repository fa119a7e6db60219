#!/usr/bin/env python3
"""Operations per lane in the innermost loops of a kernel binary that PoCL compiled (x86, AVX):
how bench/cost_model.cpp's counts were read off what the device executes.

  POCL_CACHE_DIR=/tmp/kc build/bin/corticomap bench field --points 2000 --seconds 0.01
  scripts/kernel_loop_ops.py $(find /tmp/kc -name coil_field_A.so | head -1) [--lanes 16] [--min-ops 20]

The binary is disassembled with objdump; a loop is a backward jump and the instructions between its
target and the jump; innermost loops (no other loop inside) are reported once per distinct body
(PoCL emits several copies of a kernel). This holds for loops laid out contiguously (the dipole loop,
the segments' far-form loops, the square roots and the divisions + series of cm_coil_segments_A_far,
the loops of machine_limits.cl); a loop with branches inside (the segments' general form with its
uniform far-side and series tests, the ring's series/AGM choice) is spread over the binary, and its
ranges here are not its body. Each instruction counts the lanes it processes (ymm 8, xmm
packed 4, scalar 1) divided by the work-item's lanes (--lanes, CM_LANES of the kernel): e.g. one
float16 multiply is two ymm vmulps = 1 per lane. Classes: fma (multiplies and FMAs: the FMA pipes'
work), add (additions, subtractions), sqrt, div, rcp (vrcpps/vrsqrtps), other vector (compares,
logic, blends, min/max, conversions, shuffles), and memory (instructions with a memory operand).
"""
import argparse
import collections
import re
import subprocess

CLASSES = [("fma", r"^v(mul|fn?madd|fn?msub)\w*(ps|ss)$"), ("add", r"^v(add|sub)(ps|ss)$"),
           ("sqrt", r"^vsqrt(ps|ss)$"), ("div", r"^vdiv(ps|ss)$"), ("rcp", r"^vr(sqrt|cp)(ps|ss)$")]


def lanes_of(op, args):
    if op.endswith("ss") or op.endswith("sd"):
        return 1
    return 8 if "ymm" in args else 4


def classify(op, args):
    for name, pattern in CLASSES:
        if re.match(pattern, op):
            return name
    if op.startswith("v") and ("mm" in args) and not op.startswith(("vmov", "vbroadcast", "vzeroupper")):
        return "other"
    return None


def parse(path):
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", path], capture_output=True, text=True,
                         check=True).stdout
    ins = []
    for line in out.splitlines():
        m = re.match(r"\s+([0-9a-f]+):\s+(\S+)\s*(.*)", line)
        if m:
            ins.append((int(m.group(1), 16), m.group(2), m.group(3)))
    return ins


def innermost_loops(ins):
    index = {a: i for i, (a, _, _) in enumerate(ins)}
    loops = []
    for i, (a, op, args) in enumerate(ins):
        m = re.match(r"([0-9a-f]+)", args) if op.startswith("j") else None
        if m and int(m.group(1), 16) < a and int(m.group(1), 16) in index:
            loops.append((index[int(m.group(1), 16)], i))
    return [(s, e) for s, e in loops if not any((s2, e2) != (s, e) and s <= s2 and e2 <= e for s2, e2 in loops)]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binary", help="a kernel .so from PoCL's cache (POCL_CACHE_DIR)")
    p.add_argument("--lanes", type=int, default=16, help="points per work-item (CM_LANES)")
    p.add_argument("--min-ops", type=float, default=0, help="omit loops with fewer instructions than this")
    a = p.parse_args()
    ins = parse(a.binary)
    seen = set()
    for s, e in innermost_loops(ins):
        body = ins[s:e + 1]
        per_lane = collections.Counter()
        for _, op, args in body:
            c = classify(op, args)
            if c:
                per_lane[c] += lanes_of(op, args) / a.lanes
            if "(" in args:
                per_lane["memory"] += 1 / a.lanes
        key = tuple(sorted(per_lane.items()))
        if key in seen or len(body) < a.min_ops:
            continue
        seen.add(key)
        figures = ", ".join(f"{k} {per_lane[k]:.4g}" for k in ("fma", "add", "sqrt", "div", "rcp", "other", "memory"))
        print(f"loop {body[0][0]:#x}-{body[-1][0]:#x} ({len(body)} instructions): per lane {figures}")


if __name__ == "__main__":
    main()
