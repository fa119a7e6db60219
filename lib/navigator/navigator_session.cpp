#include "navigator/navigator_session.h"

#include <cmath>

#include "core/input_error.h"

namespace cm::navigator {

void warn_untracked(NavigatorSession& s, const std::string& what, const std::string& how) {
  size_t untracked = 0;
  for (const auto& p : s.pulses) untracked += p.tracked ? 0 : 1;
  if (untracked)
    s.warnings.push_back(std::to_string(untracked) + " of " + std::to_string(s.pulses.size()) + " " + what +
                         " untracked (" + how + "): flagged, not mapped");
}

void to_json(nlohmann::json& j, const NavigatorSession& s) {
  std::vector<size_t> untracked;
  size_t with_didt = 0;
  for (size_t i = 0; i < s.pulses.size(); ++i) {
    if (!s.pulses[i].tracked) untracked.push_back(i + 1);
    if (std::isfinite(s.pulses[i].didt)) ++with_didt;
  }
  j = nlohmann::json{{"path", s.path},
                     {"format", s.format},
                     {"coordinate_space", s.coordinate_space},
                     {"frame", s.frame},
                     {"n_pulses", s.pulses.size()},
                     {"n_untracked", untracked.size()},
                     {"untracked_pulses", untracked},
                     {"n_with_didt", with_didt},
                     {"muscles", s.muscles},
                     {"warnings", s.warnings}};
}

TrackedRecords tracked_records(const NavigatorSession& s, const std::optional<Eigen::MatrixXd>& given,
                               const std::vector<std::string>& muscles) {
  const size_t n = s.pulses.size();
  const bool external = given.has_value();
  const Eigen::MatrixXd responses = given.value_or(Eigen::MatrixXd());
  if (external && static_cast<size_t>(responses.rows()) != n)
    throw InputError(located(s.path, 0,
                             "the navigator file has " + std::to_string(n) + " pulses but " +
                                 std::to_string(responses.rows()) + " response rows were given"));
  TrackedRecords out;
  std::vector<std::string> names = muscles;
  if (names.empty() && !external) names = s.muscles;
  if (names.empty() && external)
    for (Eigen::Index m = 0; m < responses.cols(); ++m) names.push_back("muscle" + std::to_string(m + 1));
  const Eigen::Index m_count = external ? responses.cols() : static_cast<Eigen::Index>(s.muscles.size());
  if (static_cast<Eigen::Index>(names.size()) != m_count)
    throw InputError(
        located(s.path, 0,
                std::to_string(names.size()) + " muscle names for " + std::to_string(m_count) + " response columns"));
  size_t with_didt = 0;
  for (const auto& p : s.pulses) with_didt += std::isfinite(p.didt) ? 1 : 0;
  if (with_didt == 0 && n > 0)
    out.warnings.push_back(
        "no pulse has a recorded dI/dt: all get 1e6 A/s (1 A/us); rank maps are unaffected, "
        "field magnitudes are relative");
  std::vector<Eigen::Matrix4d> poses;
  std::vector<double> didt;
  std::vector<std::vector<double>> rows;
  std::vector<long> lines;
  for (size_t i = 0; i < n; ++i) {
    const NavigatorPulse& p = s.pulses[i];
    if (!p.tracked) {
      out.dropped.push_back({i, "untracked (the navigator saw no coil)"});
      continue;
    }
    if (with_didt > 0 && !std::isfinite(p.didt)) {
      out.dropped.push_back({i, "no dI/dt recorded while other pulses have one"});
      continue;
    }
    std::vector<double> y;
    for (Eigen::Index m = 0; m < m_count; ++m) y.push_back(external ? responses(i, m) : p.responses[m]);
    bool finite = true;
    for (double v : y) finite &= std::isfinite(v);
    if (!finite) {
      out.dropped.push_back({i, "missing response"});
      continue;
    }
    poses.push_back(p.pose);
    didt.push_back(with_didt > 0 ? p.didt : 1e6);
    rows.push_back(y);
    lines.push_back(p.line);
    out.kept.push_back(i);
  }
  for (const auto& [i, why] : out.dropped)
    out.warnings.push_back("pulse " + std::to_string(i + 1) + " (" + s.path + ":" + std::to_string(s.pulses[i].line) +
                           ") not mapped: " + why);
  Eigen::MatrixXd Y(rows.size(), m_count);
  for (size_t r = 0; r < rows.size(); ++r)
    for (Eigen::Index m = 0; m < m_count; ++m) Y(r, m) = rows[r][m];
  // Poses were checked when read; the pulse count (>= 3 to map) is the mapping's check.
  out.records.poses = poses;
  out.records.didt = didt;
  out.records.lines = lines;
  out.records.muscles = names;
  out.records.responses = Y;
  return out;
}

}  // namespace cm::navigator
