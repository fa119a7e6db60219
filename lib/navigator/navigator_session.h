#pragma once
// What a navigator export holds, already converted to the package's conventions: per pulse (or
// marker, target, sample) the coil pose ^W T_C in world coordinates (scanner RAS mm, the NIfTI
// world of the T1 the session was navigated on, which is the SimNIBS head model's space) with the
// SimNIBS coil axes (+z into the head, +y handle), whether the coil was tracked, dI/dt, stimulator
// output, time, and any responses the navigator recorded. Untracked pulses keep an identity pose
// and tracked = false: they are flagged, never mapped (tracked_records drops them and says so).
#include <Eigen/Dense>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/describe.h"
#include "mapping/stimulation_records.h"

namespace cm::navigator {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct NavigatorPulse {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  bool tracked = true;
  double didt = kMissing;
  double stimulator_output = kMissing;
  double time_ms = kMissing;
  std::string name;
  long line = 0;
  std::vector<double> responses;  // one per NavigatorSession::muscles (NaN where missing)
};

struct NavigatorSession {
  std::string path;
  std::string format;
  std::string coordinate_space;
  std::string frame;
  std::vector<std::string> muscles;
  std::vector<NavigatorPulse> pulses;
  std::vector<std::string> warnings;
};
CM_DESCRIBE(NavigatorSession,
            "A navigator export in world RAS mm and SimNIBS coil axes; to_dict() is `corticomap session import`'s "
            "'navigator' object",
            (path),
            (format, "localite-trigger-markers, localite-instrument-markers, brainsight-samples, brainsight-targets"),
            (coordinate_space, "as the file states it (RAS, LPS, NIfTI:Aligned, Brainsight, ...)"),
            (frame, "how it was converted: ras, lps, image (T1 header), nifti-world, brainsight (T1 header)"),
            (muscles, "response names (Brainsight: EMG1, EMG2, ... in uV)"), (warnings),
            (poses, column(&NavigatorSession::pulses, &NavigatorPulse::pose),
             "(n, 4, 4) ^W T_C, SimNIBS coil axes, mm (identity where untracked)"),
            (tracked, column(&NavigatorSession::pulses, &NavigatorPulse::tracked),
             "False: the navigator saw no coil (identity / '(null)' pose)"),
            (didt, column(&NavigatorSession::pulses, &NavigatorPulse::didt),
             "A/s (Localite valueA in A/us x 1e6); NaN when not recorded"),
            (stimulator_output, column(&NavigatorSession::pulses, &NavigatorPulse::stimulator_output),
             "% of maximum output (Localite amplitudeA, Brainsight Stim. Power A)"),
            (time_ms, column(&NavigatorSession::pulses, &NavigatorPulse::time_ms),
             "Localite recordingTime; Brainsight Time (ms since midnight); NaN where not recorded"),
            (names, column(&NavigatorSession::pulses, &NavigatorPulse::name),
             "marker description / sample or target name"),
            (lines, column(&NavigatorSession::pulses, &NavigatorPulse::line), "line of the element or row in the file"),
            (
                responses,
                [](const NavigatorSession& s) {
                  Eigen::MatrixXd Y(s.pulses.size(), s.muscles.size());
                  for (size_t i = 0; i < s.pulses.size(); ++i)
                    for (size_t k = 0; k < s.muscles.size(); ++k)
                      Y(Eigen::Index(i), Eigen::Index(k)) = s.pulses[i].responses[k];
                  return Y;
                },
                "(n, muscles), NaN where missing"))

// Adds "<k> of <n> <what> untracked (<how>): flagged, not mapped" to the warnings when k > 0.
void warn_untracked(NavigatorSession& s, const std::string& what, const std::string& how);

// Summary without the poses: format, frame, counts, the untracked pulse numbers (1-based), warnings.
void to_json(nlohmann::json& j, const NavigatorSession& s);

// The pulses that can be mapped, as stimulation records: tracked ones with finite responses for
// every muscle in `muscles` (all of the session's when empty; responses may also be given per pulse
// in `responses`, pulses x muscles, e.g. MEPs from EMG; none: the session's own). didt: the recorded value; when no
// pulse has one, 1e6 A/s for all (a warning). kept[i] is the session pulse index of record i. A pulse that is
// untracked, lacks didt while others have it, or has a missing response is dropped and named in
// `dropped` (reason per pulse); nothing is dropped silently. The records are not checked for the
// >= 3 pulses a map needs (mapping::make_stimulation_records does that).
struct TrackedRecords {
  mapping::StimulationRecords records;
  std::vector<size_t> kept;
  std::vector<std::pair<size_t, std::string>> dropped;
  std::vector<std::string> warnings;
};
CM_DESCRIBE(TrackedRecords, "The mappable pulses of a session",
            (
                poses, [](const TrackedRecords& t) { return t.records.poses; }, "(n, 4, 4)"),
            (
                didt, [](const TrackedRecords& t) { return t.records.didt; }, "(n,)"),
            (
                muscles, [](const TrackedRecords& t) { return t.records.muscles; }, ""),
            (
                responses, [](const TrackedRecords& t) { return t.records.responses; }, "(n, m)"),
            (kept, "session pulse index of each record"),
            (dropped, "(session pulse index, reason) of each pulse not mapped"), (warnings))
TrackedRecords tracked_records(const NavigatorSession& session,
                               const std::optional<Eigen::MatrixXd>& responses = std::nullopt,
                               const std::vector<std::string>& muscles = {});

}  // namespace cm::navigator
