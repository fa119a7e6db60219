"""Per-vertex mapping statistics on a given field matrix: the corticomap.stats submodule of the
compiled extension (see bindings/bind_stats.cpp and docs/statistics.md)."""
from ._corticomap import stats as _stats

kendall_tau_b = _stats.kendall_tau_b
pearson = _stats.pearson
correlation_ratio = _stats.correlation_ratio
nmi = _stats.nmi
centre_of_gravity = _stats.centre_of_gravity
centre_of_gravity_point = _stats.centre_of_gravity_point
sturges_bins = _stats.sturges_bins
run_benchmark = _stats.run_benchmark
regression = _stats.regression
RegressionMap = _stats.RegressionMap

__all__ = ["kendall_tau_b", "pearson", "correlation_ratio", "nmi", "centre_of_gravity",
           "centre_of_gravity_point", "sturges_bins", "run_benchmark", "regression", "RegressionMap"]
