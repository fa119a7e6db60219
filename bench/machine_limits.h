#pragma once
// What the OpenCL device can do at most, measured on it (kernels/machine_limits.cl): the memory
// bandwidth of the STREAM triad [McCalpin1995], the fused multiply-add throughput, and the throughput
// of one square root followed by one division. The cost model (bench/cost_model.h) turns these into
// a bound for each field path [Williams2009].
#include <string>

namespace cm::bench {

struct MachineLimits {
  std::string device;         // "<platform>: <device>"
  double triad_gb_s = 0;      // GB/s (1e9 bytes) of a = b + s c over 3 x 64 MB float arrays
  double fma_gflop_s = 0;     // GFLOP/s of independent float FMAs (2 flops each)
  double sqrt_div_per_s = 0;  // (sqrt, division) pairs per second, float
};

// Each figure is the best of `repeats` timed launches after a warm-up (a best, not a median: these
// are the device's limits, and a loaded machine only lowers them). Throws when no OpenCL device exists.
MachineLimits measure_machine_limits(int repeats = 5);

}  // namespace cm::bench
