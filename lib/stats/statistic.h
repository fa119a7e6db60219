#pragma once
// The mapping statistics ([Matthaeus2008] §4.3) and the two kinds of response data (§4.5.1.3, §4.5.3.2),
// with their command-line / Python names.
#include <string>
#include <vector>

namespace cm::stats {

// kendall: tau-b (§4.3.1), pearson: rho (4.4), ratio: eta (4.14), nmi: normalised mutual
// information (4.5-4.8), cog: centre of gravity (4.15); r2-linear, r2-exp, r2-sigmoid: R^2 of a
// per-vertex least-squares fit of the pyNIBS models (stats/regression.h, [Numssen2021]).
enum class Statistic { Kendall, Pearson, Ratio, NMI, CoG, R2Linear, R2Exp, R2Sigmoid };

// amplitude: MEP sizes, expected to increase with the field at the representation site.
// threshold: stimulator output needed for a 1 mV MEP, expected to decrease with it. What each
// statistic does with threshold data is documented in docs/statistics.md: tau and rho map |S|,
// eta and NMI are unchanged (they do not see the direction), CoG weights by max(y) - y (Eq. 4.18).
enum class ResponseKind { Amplitude, Threshold };

// Kendall tau-b algorithm: O(n^2) pair counting or O(n log n) merge sort ([Knight1966]; Auto
// switches at the measured pulse counts in kendall_tau_b.h.
enum class KendallMethod { Auto, Pairs, Merge };

struct StatOptions {
  ResponseKind kind = ResponseKind::Amplitude;
  KendallMethod kendall = KendallMethod::Auto;
};

// "kendall", "pearson", "ratio", "nmi", "cog", "r2-linear", "r2-exp", "r2-sigmoid"; parse throws
// cm::InputError naming the choices.
std::string statistic_name(Statistic s);
Statistic parse_statistic(const std::string& name);
// The five of [Matthaeus2008], in the order above (what "--stat all" maps; the regression maps
// are chosen by name, they cost far more).
std::vector<Statistic> all_statistics();
// All eight.
std::vector<Statistic> known_statistics();
// True for r2-linear, r2-exp, r2-sigmoid (their layers also carry the fitted parameters).
bool is_regression(Statistic s);

// "amplitude", "threshold".
std::string response_kind_name(ResponseKind k);
ResponseKind parse_response_kind(const std::string& name);

// "auto", "pairs", "merge".
std::string kendall_method_name(KendallMethod m);
KendallMethod parse_kendall_method(const std::string& name);

// True when the statistic's best vertex is its maximum; CoG maps a normalised distance, so its
// hotspot is the minimum (value 0).
bool hotspot_is_maximum(Statistic s);

}  // namespace cm::stats
