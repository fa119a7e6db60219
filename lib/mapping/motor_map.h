#pragma once
// Motor-cortex maps ([Matthaeus2008] ch. 4): for every cortex vertex p the statistic
// S((x_1(p), y_1), ..., (x_n(p), y_n)) between the field quantity x_i(p) of pulse i and the
// responses y_i of each muscle (Eq. 4.1). Vertices are processed in chunks so memory stays
// bounded for any mesh and pulse count; on OpenCL the field matrix of a chunk never leaves the
// device. Progress on stderr for long runs.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "coil/coil.h"
#include "core/triangle_mesh.h"
#include "field/field_request.h"
#include "field/head_model.h"
#include "mapping/artificial_zeros.h"
#include "mapping/field_matrix.h"
#include "mapping/map_metrics.h"
#include "mapping/map_uncertainty.h"
#include "mapping/stimulation_records.h"
#include "stats/statistic.h"

namespace cm::mapping {

struct MapOptions {
  std::vector<stats::Statistic> statistics{stats::Statistic::Kendall};
  FieldQuantity quantity = FieldQuantity::Magnitude;
  FieldMode field = FieldMode::Grid;
  double grid_spacing = 1.5;                 // mm, for FieldMode::Grid
  FarField far_field = FarField::Multipole;  // rings of the exact field (field_matrix.h); direct: as before
  stats::ResponseKind kind = stats::ResponseKind::Amplitude;
  field::Device device = field::Device::Auto;
  bool field_summary = false;  // also return the per-vertex mean and max of x over pulses
  // Threshold data: responses at or above this code are non-responders ([Matthaeus2008] 111 %); used by
  // CoG (Eq. 4.18) and as the response of artificial zero sites.
  double no_response_value = 111.0;
  int artificial_zeros = 0;            // sites added far from the stimulated region (artificial_zeros.h)
  double artificial_radius = 60.0;     // mm, geodesic distance of their ring
  size_t max_chunk_entries = 1 << 24;  // vertices x pulses per chunk (64 MB of floats)
  // Resampling (map_uncertainty.h), for the statistics that read the field (not CoG); 0 = off.
  int permutations = 0;    // responses permuted this many times: max-statistic FWE p map
  int bootstrap = 0;       // pulses resampled with replacement this many times: hotspot region
  std::uint64_t seed = 1;  // of both; results are deterministic for a seed
  // Only resamples [begin, end) of each seeded sequence are evaluated (end -1: to the last): one shard
  // of a Dask study (issue 16, corticomap/study_map.py). The sequences do not depend on the slice, so
  // the slices' null maxima / bootstrap hotspots joined in order are those of the whole run; a layer's
  // p_fwe and region then describe the slice only, and the caller recomputes them from the joined parts.
  std::pair<int, int> permutation_slice{0, -1}, bootstrap_slice{0, -1};
  double confidence = 0.95;      // of the bootstrap hotspot region
  double metric_fraction = 0.5;  // map metrics (map_metrics.h): the part of the map >= this x max
  // air, or the sphere E is computed in (mesh frame): needs field Exact (InputError with Grid); the
  // coil must lie outside an explicit sphere at every pulse; vertices outside the model's domain
  // (field::check_sphere_geometry) are counted in a warning.
  field::HeadModel head_model;
};

// Largest --permutations / --bootstrap accepted (each is one full map).
constexpr int kMaxResamples = 100000;

struct MapLayer {
  std::string muscle;
  stats::Statistic statistic;
  std::vector<double> values;  // one per vertex
  // Regression statistics (stats/regression.h): the fitted parameters, [parameter][vertex].
  std::vector<std::string> parameter_names;
  std::vector<std::vector<double>> parameters;
  // With permutations: the maximum of the map over all vertices under each permutation of the
  // responses (sorted ascending), and the per-vertex FWE-corrected p value (1 + #{max >= value}) / (N + 1).
  std::vector<double> null_maxima, p_fwe;
  // With bootstrap: the hotspot vertex of each resampled map, and the confidence region.
  std::vector<int> bootstrap_hotspots;
  HotspotRegion region;
  MapMetrics metrics;  // of values (map_metrics.h)
};

struct MotorMap {
  std::vector<MapLayer> layers;               // muscles x statistics, muscle-major
  std::vector<double> field_mean, field_max;  // when field_summary (V/m or the chosen quantity)
  std::vector<std::string> warnings;          // constant responses etc.
  std::map<std::string, double> timing_s;     // seconds: grid_tabulation, field_and_statistics, total
  long grid_nodes = 0;                        // FieldMode::Grid: nodes of the tabulated grid (else 0)
  double grid_spacing_mm = 0;                 // FieldMode::Grid: its spacing (coarsened for large boxes)
  std::string device;                         // "opencl: <name>" or "cpu"
  ArtificialZeros artificial;                 // the sites added (empty poses when none)
};

// With options.artificial_zeros > 0 the records are extended by artificial_zeros.h first (the
// pulse count everywhere, e.g. the summary's n_pulses, then includes them). Throws cm::InputError
// for resample counts outside 0..kMaxResamples, a confidence outside (0, 1), a metric fraction
// outside (0, 1], regression statistics with threshold data or too few pulses for the model.
MotorMap compute_motor_map(const TriangleMesh& cortex, const StimulationRecords& records, const coil::Coil& coil,
                           const MapOptions& options);

// "<muscle>_<stat>", the point-data array name of a layer.
std::string layer_name(const MapLayer& layer);

}  // namespace cm::mapping
