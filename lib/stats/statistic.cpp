#include "stats/statistic.h"

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::stats {

namespace {
// Every statistic, the map statistics first (all_statistics), then the regression R^2 ones.
const EnumNames<Statistic> kStatistics = {{Statistic::Kendall, "kendall"}, {Statistic::Pearson, "pearson"},
                                          {Statistic::Ratio, "ratio"},     {Statistic::NMI, "nmi"},
                                          {Statistic::CoG, "cog"},         {Statistic::R2Linear, "r2-linear"},
                                          {Statistic::R2Exp, "r2-exp"},    {Statistic::R2Sigmoid, "r2-sigmoid"}};
const EnumNames<ResponseKind> kResponseKinds = {{ResponseKind::Amplitude, "amplitude"},
                                                {ResponseKind::Threshold, "threshold"}};
const EnumNames<KendallMethod> kKendallMethods = {
    {KendallMethod::Auto, "auto"}, {KendallMethod::Pairs, "pairs"}, {KendallMethod::Merge, "merge"}};
}  // namespace

std::string statistic_name(Statistic s) { return enum_name(kStatistics, s); }

std::vector<Statistic> all_statistics() {
  return {Statistic::Kendall, Statistic::Pearson, Statistic::Ratio, Statistic::NMI, Statistic::CoG};
}

std::vector<Statistic> known_statistics() {
  std::vector<Statistic> s;
  for (const auto& [value, name] : kStatistics) s.push_back(value);
  return s;
}

bool is_regression(Statistic s) {
  return s == Statistic::R2Linear || s == Statistic::R2Exp || s == Statistic::R2Sigmoid;
}

Statistic parse_statistic(const std::string& name) { return parse_enum(kStatistics, name, "statistic"); }

std::string response_kind_name(ResponseKind k) { return enum_name(kResponseKinds, k); }

ResponseKind parse_response_kind(const std::string& name) { return parse_enum(kResponseKinds, name, "response kind"); }

std::string kendall_method_name(KendallMethod m) { return enum_name(kKendallMethods, m); }
KendallMethod parse_kendall_method(const std::string& name) {
  return parse_enum(kKendallMethods, name, "Kendall method");
}

bool hotspot_is_maximum(Statistic s) { return s != Statistic::CoG; }

}  // namespace cm::stats
