#include "mapping/motor_map.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/input_error.h"
#include "core/progress.h"
#include "field/sampled_grid.h"
#include "mapping/hotspot.h"
#include "mapping/internal/field_matrix_source.h"
#include "opencl/opencl_runtime.h"
#include "stats/centre_of_gravity.h"
#include "stats/prepared_responses.h"
#include "stats/regression.h"

namespace cm::mapping {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The statistics that read the field matrix (all but CoG).
std::vector<stats::Statistic> field_statistics(const std::vector<stats::Statistic>& all) {
  std::vector<stats::Statistic> s;
  for (auto st : all)
    if (st != stats::Statistic::CoG) s.push_back(st);
  return s;
}

void summarise_field(const double* X, size_t V, int n, size_t offset, MotorMap& out) {
  for (size_t v = 0; v < V; ++v) {
    double sum = 0, mx = -1e300;
    for (int i = 0; i < n; ++i) {
      double x = X[i * V + v];
      sum += x;
      mx = std::max(mx, x);
    }
    out.field_mean[offset + v] = sum / n;
    out.field_max[offset + v] = mx;
  }
}

void check_options(const MapOptions& o, int n) {
  auto count = [](int v, const char* name) {
    if (v < 0 || v > kMaxResamples)
      throw InputError(std::string(name) + ": expected 0 (off) to " + std::to_string(kMaxResamples) + ", got " +
                       std::to_string(v));
  };
  count(o.permutations, "permutations");
  count(o.bootstrap, "bootstrap");
  auto slice = [](std::pair<int, int> r, int total, const char* name) {
    const int end = r.second < 0 ? total : r.second;
    if (r.first < 0 || r.first > end || end > total)
      throw InputError(std::string(name) + ": expected 0 <= begin <= end <= " + std::to_string(total) + ", got [" +
                       std::to_string(r.first) + ", " + std::to_string(r.second) + ")");
  };
  slice(o.permutation_slice, o.permutations, "permutation_slice");
  slice(o.bootstrap_slice, o.bootstrap, "bootstrap_slice");
  if (!(o.confidence > 0 && o.confidence < 1))
    throw InputError("confidence: expected a value in (0, 1), got " + std::to_string(o.confidence));
  if (!(o.metric_fraction > 0 && o.metric_fraction <= 1))
    throw InputError("metric fraction: expected a value in (0, 1], got " + std::to_string(o.metric_fraction));
  for (auto st : o.statistics)
    if (stats::is_regression(st)) {
      if (o.kind != stats::ResponseKind::Amplitude)
        throw InputError(stats::statistic_name(st) +
                         " fits MEP amplitudes (rising with the field): use --response-kind amplitude");
      stats::check_regression_pulses(stats::regression_model(st), n,
                                     "stimulation records (" + stats::statistic_name(st) + ")");
    }
}

// Running maxima over chunks: the largest value of a chunk's map and its vertex (first on ties).
void running_best(const std::vector<double>& map, size_t v0, double& best, int& vertex) {
  for (size_t v = 0; v < map.size(); ++v)
    if (vertex < 0 || map[v] > best) {
      best = map[v];
      vertex = static_cast<int>(v0 + v);
    }
}

}  // namespace

// Metrics and the bootstrap region of every layer, from its hotspot.
// Resamples [begin, end) of a whole sequence (MapOptions::permutation_slice; end -1 = to the last).
static std::vector<std::vector<int>> resample_slice(std::vector<std::vector<int>> all, std::pair<int, int> r) {
  const auto end = r.second < 0 ? all.end() : all.begin() + r.second;
  return {std::make_move_iterator(all.begin() + r.first), std::make_move_iterator(end)};
}

static void finish_layers(MotorMap& out, const TriangleMesh& cortex, const MapOptions& o) {
  for (MapLayer& layer : out.layers) {
    const bool best_max = stats::hotspot_is_maximum(layer.statistic);
    const Hotspot h = find_hotspot(layer.values, cortex, best_max);
    layer.metrics = map_metrics(layer.values, cortex, best_max, h.vertex, o.metric_fraction);
    if (!layer.bootstrap_hotspots.empty())
      layer.region = hotspot_region(cortex, h.vertex, layer.bootstrap_hotspots, o.confidence);
  }
}

std::string layer_name(const MapLayer& layer) { return layer.muscle + "_" + stats::statistic_name(layer.statistic); }

MotorMap compute_motor_map(const TriangleMesh& cortex, const StimulationRecords& session, const coil::Coil& coil,
                           const MapOptions& o) {
  const auto t_start = Clock::now();
  MotorMap out;
  ArtificialZeroOptions zo;
  zo.count = o.artificial_zeros;
  zo.radius_mm = o.artificial_radius;
  zo.kind = o.kind;
  zo.no_response_value = o.no_response_value;
  out.artificial = artificial_zeros(session, zo);
  const StimulationRecords records = with_artificial_zeros(session, out.artificial);
  if (o.head_model.kind == field::HeadModelKind::Sphere) {
    if (o.field == FieldMode::Grid)
      throw InputError(
          "head model sphere needs --field exact: the grid tabulates the coil's field in its own frame, "
          "which cannot hold the sphere's surface charges (they depend on the pose)");
  }
  const std::vector<field::Sphere> spheres = field::pose_spheres(o.head_model, records.poses);
  const size_t uncovered =
      field::check_sphere_geometry(o.head_model, spheres, coil, cortex.vertices, records.poses, false);
  if (uncovered > 0)
    out.warnings.push_back(std::to_string(uncovered) + " of " + std::to_string(cortex.vertices.rows()) +
                           " vertices lie outside the sphere model's domain for at least one pulse (explicit sphere: "
                           "outside it; fitted: not closer to the centre than the coil); they got the formula's "
                           "continuation (docs/field-accuracy.md)");
  const size_t V = static_cast<size_t>(cortex.vertices.rows());
  const int n = static_cast<int>(records.poses.size());
  const int n_muscles = static_cast<int>(records.muscles.size());
  check_options(o, n);
  const field::Device device = field::resolve_device(o.device);
  out.device = device == field::Device::OpenCL ? "opencl: " + opencl::device_name() : "cpu";

  std::vector<stats::PreparedResponses> prepared;
  for (int m = 0; m < n_muscles; ++m) {
    std::vector<double> y(records.responses.col(m).data(), records.responses.col(m).data() + n);
    prepared.push_back(stats::prepare_responses(y, "responses of " + records.muscles[m]));
    if (prepared.back().constant)
      out.warnings.push_back("responses of " + records.muscles[m] + " are constant: its maps are all zeros");
  }
  for (int m = 0; m < n_muscles; ++m)
    for (auto st : o.statistics) {
      MapLayer layer;
      layer.muscle = records.muscles[m];
      layer.statistic = st;
      layer.values.assign(V, 0.0);
      if (stats::is_regression(st)) {
        layer.parameter_names = stats::regression_parameter_names(stats::regression_model(st));
        layer.parameters.assign(layer.parameter_names.size(), std::vector<double>(V, 0.0));
      }
      out.layers.push_back(std::move(layer));
    }
  if (o.field_summary) {
    out.field_mean.assign(V, 0.0);
    out.field_max.assign(V, 0.0);
  }

  // Centre of gravity needs coil centres, not the field.
  const size_t n_stats = o.statistics.size();
  PointMatrix centres(n, 3);
  for (int i = 0; i < n; ++i) centres.row(i) = records.poses[i].topRightCorner<3, 1>().transpose();
  for (int m = 0; m < n_muscles; ++m)
    for (size_t s = 0; s < n_stats; ++s)
      if (o.statistics[s] == stats::Statistic::CoG) {
        stats::CentreOfGravity g =
            stats::centre_of_gravity(cortex.vertices, centres, prepared[m].y, o.kind, o.no_response_value);
        if (g.constant_responses && !prepared[m].constant)
          out.warnings.push_back("CoG of " + records.muscles[m] + ": " + std::to_string(g.n_responders) +
                                 " responding site(s) below the no-response value " +
                                 std::to_string(o.no_response_value) +
                                 " and no spread among them (Eq. 4.18 weights all 0): its CoG map is all zeros");
        out.layers[m * n_stats + s].values = std::move(g.map);
      }
  const std::vector<stats::Statistic> fstats = field_statistics(o.statistics);
  if (fstats.empty() && !o.field_summary) {
    finish_layers(out, cortex, o);
    out.timing_s["total"] = seconds_since(t_start);
    return out;
  }
  // Resamples, the same for every muscle and statistic; per layer the running maxima over chunks.
  const auto perms = resample_slice(permutation_samples(n, o.permutations, o.seed), o.permutation_slice);
  const auto boots = resample_slice(bootstrap_samples(n, o.bootstrap, o.seed), o.bootstrap_slice);
  std::vector<std::vector<double>> null_max(out.layers.size(), std::vector<double>(perms.size(), 0.0)),
      boot_best(out.layers.size(), std::vector<double>(boots.size(), 0.0));
  std::vector<std::vector<int>> boot_vertex(out.layers.size(), std::vector<int>(boots.size(), -1));
  double resampling_s = 0;

  Progress progress("mapping " + std::to_string(V) + " vertices x " + std::to_string(n) + " pulses", double(V));
  FieldMatrixInput in;
  in.coil = &coil;
  in.poses = records.poses;
  in.didt = records.didt;
  in.quantity = o.quantity;
  in.far_field = o.far_field;
  in.spheres = spheres;
  std::unique_ptr<field::SampledGrid> grid;
  if (coil.potential) {  // a sampled coil: its own grid (zero outside), whatever the field mode
    if (o.head_model.kind == field::HeadModelKind::Sphere)
      throw InputError("the sphere model needs a coil with current elements, not a sampled A field");
    grid = std::make_unique<field::SampledGrid>(field::potential_grid(*coil.potential));
    in.grid = grid.get();
    out.grid_nodes = static_cast<long>(grid->nx) * grid->ny * grid->nz;
    out.grid_spacing_mm = grid->spacing;
  } else if (o.field == FieldMode::Grid) {
    auto t = Clock::now();
    field::GridSpec spec = mapping_grid_spec(cortex.vertices, records.poses, o.grid_spacing);
    grid = std::make_unique<field::SampledGrid>(field::sample_coil_grid(coil, spec, field::Quantity::E, device));
    in.grid = grid.get();
    out.timing_s["grid_tabulation"] = seconds_since(t);
    out.grid_nodes = static_cast<long>(grid->nx) * grid->ny * grid->nz;
    out.grid_spacing_mm = grid->spacing;
  }

  const size_t chunk = std::max<size_t>(1, std::min(V, o.max_chunk_entries / std::max(1, n)));
  auto t_map = Clock::now();
  stats::StatOptions so;
  so.kind = o.kind;
  const std::unique_ptr<FieldMatrixSource> source = make_field_matrix_source(device, in, prepared, so, chunk);
  // One muscle, one field statistic and nothing else that reads the field matrix: the source may
  // map straight from the field (FieldMatrixSource::fused_map).
  const bool try_fused = n_muscles == 1 && fstats.size() == 1 && !stats::is_regression(fstats[0]) && perms.empty() &&
                         boots.empty() && !o.field_summary;
  const size_t fused_layer =
      try_fused ? size_t(std::find(o.statistics.begin(), o.statistics.end(), fstats[0]) - o.statistics.begin()) : 0;
  for (size_t v0 = 0; v0 < V; v0 += chunk) {
    const size_t cv = std::min(chunk, V - v0);
    if (try_fused && source->fused_map(fstats[0], 0, cortex.vertices.middleRows(v0, cv),
                                       cortex.normals.middleRows(v0, cv), out.layers[fused_layer].values.data() + v0)) {
      progress.update(double(v0 + cv));
      continue;
    }
    source->compute(cortex.vertices.middleRows(v0, cv), cortex.normals.middleRows(v0, cv));
    for (int m = 0; m < n_muscles; ++m)
      for (size_t s = 0; s < n_stats; ++s) {
        MapLayer& layer = out.layers[m * n_stats + s];
        if (stats::is_regression(o.statistics[s])) {
          std::vector<double*> params;
          for (auto& p : layer.parameters) params.push_back(p.data() + v0);
          source->regression_map(o.statistics[s], m, layer.values.data() + v0, params);
        } else if (o.statistics[s] != stats::Statistic::CoG) {
          source->statistic_map(o.statistics[s], m, layer.values.data() + v0);
        }
      }
    const auto t_resample = Clock::now();
    std::vector<double> buffer(cv), maxima(perms.size());
    for (int m = 0; m < n_muscles; ++m) {
      const std::vector<double>& y = prepared[m].y;
      auto resampled = [&](const std::vector<int>& idx) {
        std::vector<double> yr(n);
        for (int i = 0; i < n; ++i) yr[i] = y[idx[i]];
        return stats::prepare_responses(yr, "resampled responses");
      };
      std::vector<stats::PreparedResponses> permuted;
      permuted.reserve(perms.size());
      for (const auto& p : perms) permuted.push_back(resampled(p));
      for (size_t s = 0; s < n_stats; ++s) {
        if (o.statistics[s] == stats::Statistic::CoG) continue;
        const size_t l = m * n_stats + s;
        if (!perms.empty()) {
          source->permutation_maxima(o.statistics[s], m, permuted, cv, maxima.data());
          for (size_t r = 0; r < perms.size(); ++r)
            null_max[l][r] = v0 == 0 ? maxima[r] : std::max(null_max[l][r], maxima[r]);
        }
        for (size_t b = 0; b < boots.size(); ++b) {
          source->resampled_map(o.statistics[s], resampled(boots[b]), boots[b], buffer.data());
          running_best(buffer, v0, boot_best[l][b], boot_vertex[l][b]);
        }
      }
    }
    resampling_s += seconds_since(t_resample);
    if (o.field_summary) summarise_field(source->field(), cv, n, v0, out);
    progress.update(double(v0 + cv));
  }
  progress.finish();
  out.timing_s["field_and_statistics"] = seconds_since(t_map) - resampling_s;
  if (!perms.empty() || !boots.empty()) out.timing_s["resampling"] = resampling_s;
  for (size_t l = 0; l < out.layers.size(); ++l) {
    if (out.layers[l].statistic == stats::Statistic::CoG) continue;
    if (!perms.empty()) {
      out.layers[l].null_maxima = null_max[l];
      std::sort(out.layers[l].null_maxima.begin(), out.layers[l].null_maxima.end());
      out.layers[l].p_fwe = fwe_p_values(out.layers[l].values, out.layers[l].null_maxima);
    }
    out.layers[l].bootstrap_hotspots = boot_vertex[l];
  }
  finish_layers(out, cortex, o);
  out.timing_s["total"] = seconds_since(t_start);
  return out;
}

}  // namespace cm::mapping
