#pragma once
// How sure a map is (issue 14): permutation FWE significance and the bootstrap hotspot region.
// - Permutations (max statistic, [Nichols2002]): the responses are permuted N times, the map is
//   recomputed on the unchanged field matrix and its maximum over all vertices kept; the FWE-corrected
//   p value of vertex v is (1 + #{permutations with max >= S_v}) / (N + 1), exact under
//   exchangeability of the pulses (no relation between field and responses).
// - Bootstrap: the pulses (field column and response together) are resampled with replacement B
//   times and the hotspot (best vertex) of each resampled map kept. The region of confidence c is
//   the smallest set of vertices holding at least c B of the replicate hotspots: the most frequent
//   replicate hotspots, in descending count (ties: lower vertex index first), until they hold c B.
//   (Coverage on simulated sessions: docs/mapping.md, "Bootstrap hotspot region".)
// Resamples are deterministic for a seed (mt19937_64, Fisher-Yates with r() % (i + 1)).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/describe.h"
#include "core/triangle_mesh.h"

namespace cm::mapping {

// count permutations of 0..n-1 / count samples of n indices drawn with replacement.
std::vector<std::vector<int>> permutation_samples(int n, int count, std::uint64_t seed);
std::vector<std::vector<int>> bootstrap_samples(int n, int count, std::uint64_t seed);

// (1 + #{null_maxima >= value}) / (N + 1) per value; null_maxima sorted ascending, at least one
// (cm::InputError otherwise, as MapResult.null_maxima holds them).
std::vector<double> fwe_p_values(const std::vector<double>& values, const std::vector<double>& null_maxima);
// The smallest null maximum m with p_fwe(m') <= alpha for every m' > m: the ceil((1 - alpha)(N + 1))-th
// smallest (the largest when that exceeds N). Values above it are significant at alpha. InputError for
// null maxima as fwe_p_values refuses them and alpha outside (0, 1).
double fwe_threshold(const std::vector<double>& null_maxima, double alpha = 0.05);

struct HotspotRegion {
  double confidence = 0.95;
  int n_bootstrap = 0;
  int hotspot_vertex = -1;
  double radius_mm = 0;
  double area_mm2 = 0;
  double extent_mm = 0;
  double hotspot_frequency = 0;
  int n_distinct_hotspots = 0;
  std::vector<std::pair<int, int>> hotspot_counts;
  std::vector<double> mask;
};
CM_DESCRIBE(HotspotRegion, "the bootstrap confidence region of a hotspot h", (confidence), (n_bootstrap),
            (hotspot_vertex, "h"), (radius_mm, "largest distance of a region vertex from h"),
            (area_mm2, "sum of the region's vertex areas (a third of each adjacent face)"),
            (extent_mm, "largest distance between two region vertices (2 radius_mm above kExactExtentVertices)"),
            (hotspot_frequency, "share of replicates whose hotspot is h itself"), (n_distinct_hotspots),
            (hotspot_counts, "[(vertex, replicates)], most frequent first"),
            (mask, "per vertex: 1 inside the region, 0 outside"))
// {"confidence", "n_bootstrap", "radius_mm", "area_mm2", "extent_mm", "n_vertices", ...,
//  "hotspot_counts": [[vertex, replicates], ...]} (no mask).
nlohmann::json to_json(const HotspotRegion& r);

constexpr size_t kExactExtentVertices = 20000;
// InputError when hotspot_vertex or a replicate hotspot lies outside the mesh, there is no replicate,
// or confidence is outside (0, 1).
HotspotRegion hotspot_region(const TriangleMesh& mesh, int hotspot_vertex, const std::vector<int>& bootstrap_hotspots,
                             double confidence);

// Per vertex: a third of the area (mm^2) of each face it belongs to.
std::vector<double> vertex_areas(const TriangleMesh& mesh);

}  // namespace cm::mapping
