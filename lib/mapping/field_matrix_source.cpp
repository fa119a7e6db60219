#include "mapping/internal/field_matrix_source.h"

#include <algorithm>

#include "core/spatial_order.h"
#include "field/internal/device_field.h"
#include "field/internal/packed_coil.h"
#include "opencl/internal/kernel_args.h"
#include "stats/internal/stats_device.h"
#include "stats/kendall_tau_b.h"
#include "stats/regression.h"
#include "stats/stats_cpu.h"
#include "stats_kendall.h"

namespace cm::mapping {

void FieldMatrixSource::permutation_maxima(stats::Statistic s, size_t,
                                           const std::vector<stats::PreparedResponses>& permuted, size_t n_vertices,
                                           double* maxima) {
  std::vector<double> buffer(n_vertices);
  for (size_t q = 0; q < permuted.size(); ++q) {
    resampled_map(s, permuted[q], {}, buffer.data());
    maxima[q] = *std::max_element(buffer.begin(), buffer.end());
  }
}

namespace {

class CpuSource : public FieldMatrixSource {
 public:
  CpuSource(const FieldMatrixInput& in, const std::vector<stats::PreparedResponses>& y, const stats::StatOptions& o,
            size_t chunk)
      : in_(in), y_(y), o_(o), X_(chunk * in.poses.size()) {}
  void compute(const PointsRef& vertices, const PointsRef& normals) override {
    cv_ = static_cast<size_t>(vertices.rows());
    field_matrix_cpu(in_, vertices, normals, X_.data());
  }
  void statistic_map(stats::Statistic s, size_t muscle, double* values) override {
    const std::vector<double> v =
        stats::statistic_map_cpu(s, y_[muscle], stats::pulse_major(X_.data(), cv_, in_.poses.size()), o_);
    std::copy(v.begin(), v.end(), values);
  }
  void regression_map(stats::Statistic s, size_t muscle, double* r2, const std::vector<double*>& params) override {
    const stats::RegressionMap m = stats::regression_map_cpu(stats::regression_model(s), y_[muscle],
                                                             stats::pulse_major(X_.data(), cv_, in_.poses.size()));
    std::copy(m.r2.begin(), m.r2.end(), r2);
    for (size_t k = 0; k < params.size(); ++k) std::copy(m.parameters[k].begin(), m.parameters[k].end(), params[k]);
  }
  void resampled_map(stats::Statistic s, const stats::PreparedResponses& y, const std::vector<int>& pulses,
                     double* values) override {
    const size_t n = in_.poses.size();
    const double* X = X_.data();
    if (!pulses.empty()) {
      gathered_.resize(cv_ * n);
      for (size_t k = 0; k < n; ++k)
        std::copy(X_.begin() + pulses[k] * cv_, X_.begin() + (pulses[k] + 1) * cv_, gathered_.begin() + k * cv_);
      X = gathered_.data();
    }
    const std::vector<double> v = stats::statistic_map_cpu(s, y, stats::pulse_major(X, cv_, n), o_);
    std::copy(v.begin(), v.end(), values);
  }
  const double* field() override { return X_.data(); }

 private:
  std::vector<double> gathered_;
  const FieldMatrixInput& in_;
  const std::vector<stats::PreparedResponses>& y_;
  stats::StatOptions o_;
  std::vector<double> X_;
  size_t cv_ = 0;
};

// The per-pulse arguments every field-matrix kernel takes after its coil or grid group
// (kernels/field_matrix.cl, field_matrix_exact.cl).
struct PulseArgs {
  cl::Buffer poses, didt;
  cl_int n_pulses;
  cl::Buffer vertices, normals;
  cl_int n_vertices, kind;
  cl::Buffer X;
  auto fields() const { return std::tie(poses, didt, n_pulses, vertices, normals, n_vertices, kind, X); }
};
struct GridMatrixArgs {
  field::DeviceGrid grid;
  PulseArgs pulses;
  cl::Buffer outside;  // one int per vertex: 1 where some pulse fell outside the grid
  auto fields() const { return std::tie(grid, pulses, outside); }
};
struct FixupArgs {
  field::DeviceCoil coil;
  field::DeviceRingGroups groups;
  PulseArgs pulses;
  cl::Buffer list;  // the vertices to fill
  cl_int n_list;
  auto fields() const { return std::tie(coil, groups, pulses, list, n_list); }
};
struct CoilMatrixArgs {
  field::DeviceCoil coil;
  field::DeviceRingGroups groups;
  PulseArgs pulses;
  auto fields() const { return std::tie(coil, groups, pulses); }
};
struct SphereMatrixArgs {
  field::DeviceCoil coil;
  cl::Buffer centres;  // the sphere centre in each pulse's coil frame
  PulseArgs pulses;
  auto fields() const { return std::tie(coil, centres, pulses); }
};

struct KendallGridArgs {
  field::DeviceGrid grid;
  cl::Buffer poses, didt;
  cl_int n_pulses;
  cl::Buffer vertices, normals;
  cl_int n_vertices, kind;
  cl::Buffer order, group_start;
  cl_long n2;
  cl_int take_abs;
  cl::Buffer out, outside;
  auto fields() const {
    return std::tie(grid, poses, didt, n_pulses, vertices, normals, n_vertices, kind, order, group_start, n2, take_abs,
                    out, outside);
  }
};

// CM_LANES of kernels/field_matrix.cl and field_matrix_exact.cl: vertices per work-item.
constexpr size_t kLanes = 16;

struct GatherArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer pulses;
  cl_int n;
  cl::Buffer out;
  auto fields() const { return std::tie(X, V, pulses, n, out); }
};

// out_v[3k + j] = vertices(order[k], j) and out_n likewise, as floats. The rows are read in a random
// order: each is prefetched kPrefetchRows iterations ahead, so that many cache misses are in flight
// at once instead of the few the out-of-order window reaches.
void gather_rows(const PointsRef& vertices, const PointsRef& normals, const std::vector<int>& order, float* out_v,
                 float* out_n) {
  constexpr size_t kPrefetchRows = 32;
  const size_t n = order.size();
  const double *v = vertices.data(), *nr = normals.data();
  const Eigen::Index sv = vertices.outerStride(), sn = normals.outerStride();
  for (size_t k = 0; k < n; ++k) {
    if (k + kPrefetchRows < n) {
      const Eigen::Index r = order[k + kPrefetchRows];
      __builtin_prefetch(v + r * sv);  // a row of 3 doubles spans at most 2 cache lines
      __builtin_prefetch(v + r * sv + 2);
      __builtin_prefetch(nr + r * sn);
      __builtin_prefetch(nr + r * sn + 2);
    }
    const Eigen::Index r = order[k];
    for (int j = 0; j < 3; ++j) {
      out_v[3 * k + j] = static_cast<float>(v[r * sv + j]);
      out_n[3 * k + j] = static_cast<float>(nr[r * sn + j]);
    }
  }
}

class OpenCLSource : public FieldMatrixSource {
 public:
  OpenCLSource(const FieldMatrixInput& in, const std::vector<stats::PreparedResponses>& y, const stats::StatOptions& o,
               size_t chunk)
      : grid_(in.grid), o_(o), n_(in.poses.size()), chunk_(chunk) {
    coil_ = field::upload_coil(*in.coil);
    groups_ = field::upload_ring_groups(*in.coil, in.far_field == FarField::Multipole);
    sphere_ = !in.spheres.empty();
    if (sphere_) {
      const std::vector<double> c = field::sphere_centres_in_coil(in.spheres, in.poses);
      centres_ = opencl::upload(std::vector<float>(c.begin(), c.end()));
    }
    poses_ = opencl::upload(field::pack_poses<float>(in.poses));
    didt_ = opencl::upload(std::vector<float>(in.didt.begin(), in.didt.end()));
    kind_ = static_cast<cl_int>(in.quantity);
    for (const auto& r : y) y_.push_back(stats::upload_responses(r));
    X_ = opencl::device_buffer<float>(chunk * n_ + stats::kRegressionPadding);
    vertices_ = opencl::device_buffer<float>(3 * chunk, CL_MEM_READ_ONLY | CL_MEM_ALLOC_HOST_PTR);
    normals_ = opencl::device_buffer<float>(3 * chunk, CL_MEM_READ_ONLY | CL_MEM_ALLOC_HOST_PTR);
    map_ = opencl::device_buffer<float>(chunk, CL_MEM_WRITE_ONLY);
    if (grid_) {
      outside_ = opencl::device_buffer<cl_int>(chunk);
      field::device_grid(*grid_);  // the table to the device now if the tabulation did not put it there
    }
  }
  void compute(const PointsRef& vertices, const PointsRef& normals) override {
    const PulseArgs pulses = upload_chunk(vertices, normals);
    if (cv_ == 0) return;
    if (grid_) {
      // Grid entries first; those outside the grid (NaN) are then filled from the exact elements, at
      // the vertices the grid kernel flagged.
      opencl::run("field_matrix.cl", "field_matrix_grid", GridMatrixArgs{field::device_grid(*grid_), pulses, outside_},
                  (cv_ + kLanes - 1) / kLanes);
      const std::vector<cl_int> list = flagged_vertices();
      if (!list.empty())
        opencl::run("field_matrix.cl", "field_matrix_fixup",
                    FixupArgs{coil_, groups_, pulses, opencl::upload(list), static_cast<cl_int>(list.size())},
                    (list.size() + kLanes - 1) / kLanes);
    } else {
      if (sphere_)
        opencl::run("field_matrix_exact.cl", "field_matrix_exact_sphere", SphereMatrixArgs{coil_, centres_, pulses},
                    (cv_ + kLanes - 1) / kLanes);
      else
        opencl::run("field_matrix_exact.cl", "field_matrix_exact", CoilMatrixArgs{coil_, groups_, pulses},
                    (cv_ + kLanes - 1) / kLanes);
    }
  }
  // Grid and Kendall by pair counts: kernels/grid_kendall_map.cl, the field of each vertex in private
  // memory only. Its vertices with a pulse outside the grid are then mapped again as a chunk of their
  // own through compute + statistic_map (the exact field for those entries).
  bool fused_map(stats::Statistic s, size_t muscle, const PointsRef& vertices, const PointsRef& normals,
                 double* values) override {
    if (!grid_ || s != stats::Statistic::Kendall ||
        stats::resolve_kendall_method(o_.kendall, static_cast<int>(n_), true) != stats::KendallMethod::Pairs ||
        n_ > CM_KENDALL_PAIRS_MAX_N)
      return false;
    const stats::DeviceResponses& y = y_[muscle];
    if (y.constant) {  // as statistic_map_opencl: zeros
      std::fill(values, values + vertices.rows(), 0.0);
      return true;
    }
    const PulseArgs pulses = upload_chunk(vertices, normals);
    if (cv_ == 0) return true;
    opencl::run("grid_kendall_map.cl", "grid_kendall_map",
                KendallGridArgs{field::device_grid(*grid_), pulses.poses, pulses.didt, pulses.n_pulses, pulses.vertices,
                                pulses.normals, pulses.n_vertices, pulses.kind, y.order, y.group_start, y.n2,
                                o_.kind == stats::ResponseKind::Threshold ? 1 : 0, map_, outside_},
                (cv_ + kLanes - 1) / kLanes);
    read_map(map_, 0, values, "reading a map");
    const std::vector<cl_int> list = flagged_vertices();
    if (list.empty()) return true;
    std::vector<int> rows(list.size());  // in the caller's order
    for (size_t k = 0; k < list.size(); ++k) rows[k] = order_[list[k]];
    PointMatrix fv(rows.size(), 3), fn(rows.size(), 3);
    for (size_t k = 0; k < rows.size(); ++k) {
      fv.row(k) = vertices.row(rows[k]);
      fn.row(k) = normals.row(rows[k]);
    }
    compute(fv, fn);
    std::vector<double> fixed(rows.size());
    statistic_map(s, muscle, fixed.data());
    for (size_t k = 0; k < rows.size(); ++k) values[rows[k]] = fixed[k];
    return true;
  }
  void statistic_map(stats::Statistic s, size_t muscle, double* values) override {
    stats::statistic_map_opencl(s, y_[muscle], X_, cv_, map_, 0, o_);
    read_map(map_, 0, values, "reading a map");
  }
  void regression_map(stats::Statistic s, size_t muscle, double* r2, const std::vector<double*>& params) override {
    if (params_.get() == nullptr) params_ = opencl::device_buffer<float>(chunk_ * 4);
    stats::regression_map_opencl(stats::regression_model(s), y_[muscle], X_, cv_, map_, 0, params_);
    read_map(map_, 0, r2, "reading a map");
    for (size_t k = 0; k < params.size(); ++k) read_map(params_, k, params[k], "reading the fitted parameters");
  }
  void resampled_map(stats::Statistic s, const stats::PreparedResponses& y, const std::vector<int>& pulses,
                     double* values) override {
    const stats::DeviceResponses dy = stats::upload_responses(y);
    const cl::Buffer* X = &X_;
    if (!pulses.empty()) {
      if (gathered_.get() == nullptr) gathered_ = opencl::device_buffer<float>(chunk_ * n_ + stats::kRegressionPadding);
      opencl::run("stats_map.cl", "stats_gather_pulses",
                  GatherArgs{X_, static_cast<cl_int>(cv_), opencl::upload(pulses), static_cast<cl_int>(n_), gathered_},
                  cv_);
      X = &gathered_;
    }
    stats::statistic_map_opencl(s, dy, *X, cv_, map_, 0, o_);
    read_map(map_, 0, values, "reading a map");
  }
  void permutation_maxima(stats::Statistic s, size_t muscle, const std::vector<stats::PreparedResponses>& permuted,
                          size_t n_vertices, double* maxima) override {
    std::vector<int> orders;
    orders.reserve(permuted.size() * n_);
    for (const auto& p : permuted) orders.insert(orders.end(), p.order.begin(), p.order.end());
    if (!stats::permutation_maxima_opencl(s, y_[muscle], orders, permuted.size(), X_, n_vertices, o_, maxima))
      FieldMatrixSource::permutation_maxima(s, muscle, permuted, n_vertices, maxima);
  }
  const double* field() override {
    host_.resize(cv_ * n_);
    for (size_t i = 0; i < n_; ++i) read_map(X_, i, host_.data() + i * cv_, "reading the field");
    return host_.data();
  }

 private:
  // Row `row` (cv_ values from row * cv_) of a device buffer in the computed order, into out in the
  // caller's order (through the buffer's host mapping).
  void read_map(const cl::Buffer& buffer, size_t row, double* out, const std::string& what) {
    if (cv_ == 0) return;
    const float* host = opencl::map_buffer<const float>(buffer, CL_MAP_READ, sizeof(float) * row * cv_, cv_, what);
    for (size_t k = 0; k < cv_; ++k) out[order_[k]] = host[k];
    opencl::unmap_buffer(buffer, host, what);
  }

  // The chunk in a spatially coherent order (core/spatial_order.h) on the device: work-groups and
  // 16-lane vectors then get neighbouring vertices, whose grid lookups share cache lines and whose
  // lanes agree on a ring group's multipole test. X and the maps on the device are in that order;
  // everything read back is returned in the caller's order (order_). The vertices and normals are
  // gathered as floats straight into the host mapping of the source's two point buffers (no copy on
  // CPU devices).
  PulseArgs upload_chunk(const PointsRef& vertices, const PointsRef& normals) {
    cv_ = static_cast<size_t>(vertices.rows());
    if (cv_ == 0) return {};
    order_ = spatial_order(vertices);
    float* sv =
        opencl::map_buffer<float>(vertices_, CL_MAP_WRITE_INVALIDATE_REGION, 0, 3 * cv_, "the chunk's vertices");
    float* sn = opencl::map_buffer<float>(normals_, CL_MAP_WRITE_INVALIDATE_REGION, 0, 3 * cv_, "the chunk's normals");
    gather_rows(vertices, normals, order_, sv, sn);
    opencl::unmap_buffer(vertices_, sv, "the chunk's vertices");
    opencl::unmap_buffer(normals_, sn, "the chunk's normals");
    return PulseArgs{poses_, didt_, static_cast<cl_int>(n_), vertices_, normals_, static_cast<cl_int>(cv_), kind_, X_};
  }
  // The vertices (computed order) that the last grid kernel flagged as having a pulse outside the grid.
  std::vector<cl_int> flagged_vertices() {
    const cl_int* flags = opencl::map_buffer<const cl_int>(outside_, CL_MAP_READ, 0, cv_, "the grid's outside flags");
    std::vector<cl_int> list;
    for (size_t v = 0; v < cv_; ++v)
      if (flags[v]) list.push_back(static_cast<cl_int>(v));
    opencl::unmap_buffer(outside_, flags, "the grid's outside flags");
    return list;
  }

  const field::SampledGrid* grid_;
  stats::StatOptions o_;
  size_t n_, chunk_;
  field::DeviceCoil coil_;
  field::DeviceRingGroups groups_;
  std::vector<int> order_;  // of the last chunk: its k-th computed vertex is vertex order_[k]
  cl::Buffer poses_, didt_, X_, map_, centres_, params_, gathered_, outside_, vertices_, normals_;
  bool sphere_ = false;
  cl_int kind_ = 0;
  std::vector<stats::DeviceResponses> y_;
  std::vector<double> host_;
  size_t cv_ = 0;
};

}  // namespace

std::unique_ptr<FieldMatrixSource> make_field_matrix_source(field::Device device, const FieldMatrixInput& in,
                                                            const std::vector<stats::PreparedResponses>& responses,
                                                            const stats::StatOptions& options, size_t chunk) {
  if (device == field::Device::OpenCL) return std::make_unique<OpenCLSource>(in, responses, options, chunk);
  return std::make_unique<CpuSource>(in, responses, options, chunk);
}

}  // namespace cm::mapping
