"""`python -m corticomap.bench plan [--json]`: path-optimisation timings (bench/plan_benchmark.h),
the thesis' case A = 10 pitches, M = 8 configurations, n = 25 poses; thesis ~950 ms (coc) and
~280 ms (rjm) including initialisation."""
import json

from ._corticomap import planning as _planning

KEYS = ("coc_optimal_path_ms", "rjm_optimal_path_ms", "greedy_path_ms", "ik_solves_per_s")


def measure(repeats=5, include_eager=True):
    """The benchmark figures as a dict (times in ms)."""
    return _planning.bench_plan(repeats, include_eager).to_dict()


def run(json_output, *args):
    """Prints the figures (JSON when json_output); returns 0 (the exit status). Extra arguments: --repeats N,
    --no-eager (skip the every-edge reference timings)."""
    repeats, include_eager = 5, True
    args = list(args)
    if "--no-eager" in args:
        include_eager = False
        args.remove("--no-eager")
    if len(args) == 2 and args[0] == "--repeats":
        repeats = int(args[1])
    elif args:
        raise SystemExit("bench plan: unknown arguments %r (expected --repeats N, --no-eager)" % (args,))
    b = measure(repeats, include_eager)
    if json_output:
        print(json.dumps(b, indent=2, sort_keys=True))
    else:
        print("path optimisation, Viper s850, n = %d, A = %d, M = %d (%.1f vertices per layer, %d edges)"
              % (b["n"], b["A"], b["M"], b["mean_layer_size"], b["edges"]))
        print("  coc optimal path  %8.2f ms  (thesis ~950 ms)" % b["coc_optimal_path_ms"])
        print("  rjm optimal path  %8.2f ms  (thesis ~280 ms)" % b["rjm_optimal_path_ms"])
        print("  greedy path       %8.2f ms" % b["greedy_path_ms"])
        if include_eager:
            print("  coc eager DP      %8.2f ms, thesis graph algorithm %.2f ms (every edge evaluated)"
                  % (b["coc_dp_eager_ms"], b["coc_graph_algorithm_ms"]))
        print("  inverse kinematics %.0f solves/s" % b["ik_solves_per_s"])
    return 0
