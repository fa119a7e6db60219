#pragma once
// Internal to the mapping engine: the field matrix of one chunk of vertices and the statistic maps
// over it, on one device. compute_motor_map runs one chunk loop over a source: the CPU source
// computes X in double on the host, the OpenCL source keeps X on the device for the statistics
// kernels and reads back only the maps (and X itself when the field summary is asked for).
#include <memory>
#include <vector>

#include "core/point_matrix.h"
#include "field/field_request.h"
#include "mapping/field_matrix.h"
#include "stats/prepared_responses.h"
#include "stats/statistic.h"

namespace cm::mapping {

class FieldMatrixSource {
 public:
  virtual ~FieldMatrixSource() = default;
  // X of one chunk (at most the chunk size given at creation): rows of vertices and unit normals.
  virtual void compute(const PointsRef& vertices, const PointsRef& normals) = 0;
  // The map of s (not CoG) for responses[muscle] over the last chunk: one value per vertex into values.
  virtual void statistic_map(stats::Statistic s, size_t muscle, double* values) = 0;
  // A regression statistic's map (R^2 into r2) and its fitted parameters (params[k][v]) over the last chunk.
  virtual void regression_map(stats::Statistic s, size_t muscle, double* r2, const std::vector<double*>& params) = 0;
  // The map of s over the last chunk for other responses y (same pulse count; a permutation), and
  // with non-empty `pulses` the field column pulses[k] in place of column k (a bootstrap resample).
  virtual void resampled_map(stats::Statistic s, const stats::PreparedResponses& y, const std::vector<int>& pulses,
                             double* values) = 0;
  // The permutation test's null maxima over the last chunk (n_vertices of them): maxima[q] = max of
  // the map of s for permuted[q] (permutations of responses[muscle]). By default one resampled_map
  // per permutation; the OpenCL source batches what its kernels can.
  virtual void permutation_maxima(stats::Statistic s, size_t muscle,
                                  const std::vector<stats::PreparedResponses>& permuted, size_t n_vertices,
                                  double* maxima);
  // The map of s for responses[muscle] over a chunk (rows of vertices and unit normals) straight from
  // the field, one value per vertex into values, equal to compute + statistic_map, where the source
  // has such a path: the OpenCL source with a grid for Kendall by pair counts (kernels/
  // grid_kendall_map.cl; the field matrix never goes to global memory). Returns false, doing nothing,
  // elsewhere. Leaves no last chunk to read (call compute before the other methods).
  virtual bool fused_map(stats::Statistic, size_t, const PointsRef&, const PointsRef&, double*) { return false; }
  // The last chunk's X, pulse-major (n_pulses x chunk vertices), as double.
  virtual const double* field() = 0;
};

// device: Cpu or OpenCL (resolved). `responses` must outlive the source.
std::unique_ptr<FieldMatrixSource> make_field_matrix_source(field::Device device, const FieldMatrixInput& in,
                                                            const std::vector<stats::PreparedResponses>& responses,
                                                            const stats::StatOptions& options, size_t chunk);

}  // namespace cm::mapping
