#pragma once
// What the OpenCL device can do at most, measured on it (kernels/machine_limits.cl): the memory
// bandwidth of the STREAM triad [McCalpin1995], and the throughput of fused multiply-adds, square
// roots, divisions and (square root, division) pairs, each in float16 lanes with independent chains as
// the field kernels run (so the figures are throughputs, not latencies). The cost model
// (bench/cost_model.h) turns these into a bound for each field path [Williams2009].
#include <string>

namespace cm::bench {

struct MachineLimits {
  std::string device;         // "<platform>: <device>"
  double triad_gb_s = 0;      // GB/s (1e9 bytes) of a = b + s c over 3 x 64 MB float arrays
  double fma_gflop_s = 0;     // GFLOP/s of independent float FMAs (2 flops each): 2e-9 x FMAs per second
  double sqrt_per_s = 0;      // float square roots per second
  double div_per_s = 0;       // float divisions per second
  double sqrt_div_per_s = 0;  // (sqrt, then division) pairs per second: 1 / (1/sqrt + 1/div) when one unit does both
  double fma_per_s() const { return fma_gflop_s * 1e9 / 2; }
};

// Each figure is the best of `repeats` timed launches after a warm-up (a best, not a median: these
// are the device's limits, and a loaded machine only lowers them). Throws when no OpenCL device exists.
MachineLimits measure_machine_limits(int repeats = 5);

// The larger of each figure of two measurements (the device of `a`).
MachineLimits best_of(const MachineLimits& a, const MachineLimits& b);

}  // namespace cm::bench
