#include "stats/statistic.h"

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::stats {

std::string statistic_name(Statistic s) {
  switch (s) {
    case Statistic::Kendall: return "kendall";
    case Statistic::Pearson: return "pearson";
    case Statistic::Ratio: return "ratio";
    case Statistic::NMI: return "nmi";
    case Statistic::CoG: return "cog";
  }
  return "?";
}

std::vector<Statistic> all_statistics() {
  return {Statistic::Kendall, Statistic::Pearson, Statistic::Ratio, Statistic::NMI, Statistic::CoG};
}

Statistic parse_statistic(const std::string& name) {
  for (Statistic s : all_statistics())
    if (statistic_name(s) == name) return s;
  throw InputError("unknown statistic '" + name + "' (expected kendall, pearson, ratio, nmi or cog)");
}

std::string response_kind_name(ResponseKind k) { return k == ResponseKind::Amplitude ? "amplitude" : "threshold"; }

ResponseKind parse_response_kind(const std::string& name) {
  if (name == "amplitude") return ResponseKind::Amplitude;
  if (name == "threshold") return ResponseKind::Threshold;
  throw InputError("unknown response kind '" + name + "' (expected amplitude or threshold)");
}

namespace {
const EnumNames<KendallMethod> kKendallMethods = {
    {KendallMethod::Auto, "auto"}, {KendallMethod::Pairs, "pairs"}, {KendallMethod::Merge, "merge"}};
}

std::string kendall_method_name(KendallMethod m) { return enum_name(kKendallMethods, m); }
KendallMethod parse_kendall_method(const std::string& name) { return parse_enum(kKendallMethods, name, "Kendall method"); }

bool hotspot_is_maximum(Statistic s) { return s != Statistic::CoG; }

}  // namespace cm::stats
