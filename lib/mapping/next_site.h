#pragma once
// The adaptive next coil site (issue 14 item 4; "fast mapping", [Matthaeus2008] §6.4.3.2): from the pulses so
// far, rank candidate coil poses (a `plan grid` on the scalp, several yaws) by how well one more pulse there
// would separate the leading candidate hotspots, and return the best.
//
// Criterion (field-order concordance of the leading pairs). Map the pulses so far (motor_map.h) and take the
// leading candidates L: the `leading` best vertices of the map and those tied with them (weights 1), or with
// `bootstrap` B > 0 the distinct bootstrap hotspots (map_uncertainty.h; weight = share of replicates). Two vertices a,
// b get different Kendall tau only through pulse pairs (i, j) that their fields order differently, sgn(x_a(i) - x_a(j))
// != sgn(x_b(i) - x_b(j)): when the fields order every pair alike, no response can tell a from b. A new pulse p adds
// the n pairs (p, i); the share of them that a and b order alike is
//   C_ab(p) = (1/n) sum_i sgn(x_a(p) - x_a(i)) sgn(x_b(p) - x_b(i))   in [-1, 1],
// and the candidate's score is the weighted mean over the leading pairs,
//   C(p) = sum_{a<b in L} w_a w_b C_ab(p) / sum_{a<b} w_a w_b.
// The best site has the lowest C(p): the most pulse pairs that order the leading candidates differently,
// i.e. the most chances for the responses to decide between them. It is the rank (Kendall) form of
// pyNIBS' field decorrelation ([Numssen2021]: coil positions chosen to minimise the mutual coherence of
// the elements' fields); a pulse whose field is higher (or lower) than every earlier pulse at all leading
// vertices scores 1, the worst. Fields x are the chosen quantity, exact (coil elements, CPU double) at the
// leading vertices for the pulses so far and every candidate (at the last pulse's dI/dt). Units mm, A/s, V/m.
#include <Eigen/Dense>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coil/coil.h"
#include "core/describe.h"
#include "core/triangle_mesh.h"
#include "field/field_request.h"
#include "mapping/candidate_sites.h"
#include "mapping/field_matrix.h"
#include "mapping/hotspot.h"
#include "mapping/motor_map.h"
#include "mapping/stimulation_records.h"
#include "stats/statistic.h"

namespace cm::mapping {

struct NextSiteOptions {
  std::string muscle;  // response column; empty: the first
  // The map of the pulses so far: one statistic (Kendall by default); quantity, field (grid or exact; the
  // criterion's fields are always exact), grid spacing, response kind, device; bootstrap > 0 takes the leading
  // candidates from that many bootstrap replicates (seed), 0 from the map's best vertices.
  MapOptions map;
  int count = 5;     // poses returned (all candidates when fewer)
  int leading = 32;  // leading candidates: the best vertices of the map
  // A candidate already stimulated (a pulse within visited_mm of its centre, handle within visited_deg) ranks
  // after every other: a repeat adds no new field ordering (its pair with the earlier pulse has sgn 0) but
  // keeps its score, so a greedy choice would return to it and stop gathering the data that could move the
  // leading set (docs/mapping.md: the closed-loop study). visited_mm <= 0 turns this off.
  double visited_mm = 2.0;
  double visited_deg = 10.0;
};

// Largest --leading accepted (the criterion costs leading x (pulses + candidates) field evaluations).
constexpr int kMaxLeading = 10000;
constexpr size_t kMaxLeadingTies = 256;

struct LeadingCandidates {
  std::string source;  // "top" or "bootstrap"
  std::vector<int> vertices;
  std::vector<double> weights;  // top: 1 each; bootstrap: share of the replicates
};

// The `leading` best vertices of a map (largest values, or smallest when !best_is_maximum), best first, ties
// by the lower vertex index, and every vertex tied with the leading-th (few pulses give many equal tau): a
// cut through a tie would pick vertices by their index. Ties beyond max(leading, kMaxLeadingTies) vertices
// in all are thinned to evenly spaced members of the tie (in index order).
LeadingCandidates leading_vertices(const std::vector<double>& values, bool best_is_maximum, int leading);
// The distinct bootstrap hotspots, most frequent first (ties by vertex), weight = share of replicates.
LeadingCandidates bootstrap_leading(const std::vector<int>& bootstrap_hotspots);

// C(p) for every candidate p (see above). so_far: leading x n fields of the pulses so far; candidates:
// leading x P fields of the candidates; weights: one per leading vertex (>= 0; empty: 1 each). With fewer
// than two leading vertices (no pairs) every score is 0. Throws InputError naming so_far and candidates, or
// weights, when their row counts differ.
std::vector<double> site_concordance(const Eigen::MatrixXd& so_far, const Eigen::MatrixXd& candidates,
                                     std::vector<double> weights);
// Candidate indices by ascending score (ties: lower index first), candidates marked visited after all others,
// the first `count`.
std::vector<int> best_sites(const std::vector<double>& scores, int count, const std::vector<char>& visited = {});

// Per candidate: 1 when a pulse so far lies within `mm` of its coil centre with its handle axis (+y) within
// `deg` of the candidate's; mm <= 0 marks none.
std::vector<char> visited_sites(const std::vector<Eigen::Matrix4d>& candidates,
                                const std::vector<Eigen::Matrix4d>& pulses, double mm, double deg);

struct RankedSite {
  int rank = 0;
  int candidate = 0;
  std::string file;
  int index = 0;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  double concordance = 0;
  bool visited = false;
};
CM_DESCRIBE(RankedSite, "one ranked candidate", (rank, "1 = best"),
            (candidate, "index over all candidates (files concatenated)"),
            (file, "its `plan grid` file ('' from arrays)"),
            (index, "in its file's targets (the array index from arrays)"), (pose, "(4, 4) ^M T_C"),
            (concordance, "C(p), lower is better"),
            (visited, "a pulse so far was given here (ranked after the others)"))

void to_json(nlohmann::json& j, const RankedSite& s);  // the described fields

struct NextSiteResult {
  std::string muscle;
  stats::Statistic statistic = stats::Statistic::Kendall;
  int n_pulses = 0, n_candidates = 0;
  Hotspot hotspot;
  LeadingCandidates leading;
  std::vector<RankedSite> ranked;
  std::vector<double> concordance;
  int n_visited = 0;  // candidates already stimulated
  std::vector<std::string> warnings;
};
CM_DESCRIBE(NextSiteResult, "the ranked next coil sites", (muscle),
            (
                stat, [](const NextSiteResult& r) { return stats::statistic_name(r.statistic); }, ""),
            (n_pulses), (n_candidates), (hotspot, "of the map of the pulses so far"),
            (leading_vertices, numbers([](const NextSiteResult& r) { return r.leading.vertices; }),
             "the candidates separated: the map's best vertices"),
            (
                leading_weights, [](const NextSiteResult& r) { return r.leading.weights; },
                "top: 1 each; bootstrap: share of the replicates"),
            (
                leading_source, [](const NextSiteResult& r) { return r.leading.source; }, "'top' or 'bootstrap'"),
            (ranked, "RankedSite, best first"), (concordance, "(n_candidates,) C(p) of every candidate, input order"),
            (warnings))
// {"muscle", "stat", "criterion", "n_pulses", "n_candidates", "hotspot": {hotspot keys of map's summary},
//  "leading": {"source", "vertices", "weights"}, "ranked": [{"rank", "candidate", "file", "index", "pose",
//  "concordance", "visited"}, ...], "concordance": [...], "n_visited", "warnings": [...]}.
void to_json(nlohmann::json& j, const NextSiteResult& r);

// Maps the records (the chosen muscle only), picks the leading candidates and ranks the candidates.
// Throws InputError for an unknown muscle, count < 1, leading outside 2..kMaxLeading, other than one
// statistic, permutations or artificial zeros asked for, and whatever the map refuses (bootstrap counts ...).
NextSiteResult next_site(const TriangleMesh& cortex, const StimulationRecords& records, const coil::Coil& coil,
                         const CandidateSites& candidates, const NextSiteOptions& options);

}  // namespace cm::mapping
