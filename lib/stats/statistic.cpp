#include "stats/statistic.h"

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::stats {

std::string statistic_name(Statistic s) {
  switch (s) {
    case Statistic::Kendall:
      return "kendall";
    case Statistic::Pearson:
      return "pearson";
    case Statistic::Ratio:
      return "ratio";
    case Statistic::NMI:
      return "nmi";
    case Statistic::CoG:
      return "cog";
    case Statistic::R2Linear:
      return "r2-linear";
    case Statistic::R2Exp:
      return "r2-exp";
    case Statistic::R2Sigmoid:
      return "r2-sigmoid";
  }
  return "?";
}

std::vector<Statistic> all_statistics() {
  return {Statistic::Kendall, Statistic::Pearson, Statistic::Ratio, Statistic::NMI, Statistic::CoG};
}

std::vector<Statistic> known_statistics() {
  std::vector<Statistic> s = all_statistics();
  s.insert(s.end(), {Statistic::R2Linear, Statistic::R2Exp, Statistic::R2Sigmoid});
  return s;
}

bool is_regression(Statistic s) {
  return s == Statistic::R2Linear || s == Statistic::R2Exp || s == Statistic::R2Sigmoid;
}

Statistic parse_statistic(const std::string& name) {
  for (Statistic s : known_statistics())
    if (statistic_name(s) == name) return s;
  throw InputError("unknown statistic '" + name +
                   "' (expected kendall, pearson, ratio, nmi, cog, r2-linear, r2-exp or r2-sigmoid)");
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
KendallMethod parse_kendall_method(const std::string& name) {
  return parse_enum(kKendallMethods, name, "Kendall method");
}

bool hotspot_is_maximum(Statistic s) { return s != Statistic::CoG; }

}  // namespace cm::stats
