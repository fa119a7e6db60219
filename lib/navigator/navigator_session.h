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
#include <string>
#include <vector>

#include "mapping/stimulation_records.h"

namespace cm::navigator {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct NavigatorPulse {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  // ^W T_C, SimNIBS coil axes, mm
  bool tracked = true;                                 // false: the navigator saw no coil (identity / "(null)" pose)
  double didt = kMissing;                              // A/s (Localite valueA in A/us x 1e6); NaN when not recorded
  double stimulator_output = kMissing;  // % of maximum output (Localite amplitudeA, Brainsight Stim. Power A)
  double time_ms = kMissing;            // Localite recordingTime; Brainsight Time (ms since midnight)
  std::string name;                     // marker description / sample or target name
  long line = 0;                        // line of the element or row in the file
  std::vector<double> responses;        // one per NavigatorSession::muscles (NaN where missing)
};

struct NavigatorSession {
  std::string path;
  std::string format;  // localite-trigger-markers, localite-instrument-markers, brainsight-samples, brainsight-targets
  std::string coordinate_space;  // as the file states it (RAS, LPS, NIfTI:Aligned, Brainsight, ...)
  std::string frame;  // how it was converted: ras, lps, image (T1 header), nifti-world, brainsight (T1 header)
  std::vector<std::string> muscles;  // response names (Brainsight: EMG1, EMG2, ... in uV)
  std::vector<NavigatorPulse> pulses;
  std::vector<std::string> warnings;
};

// Adds "<k> of <n> <what> untracked (<how>): flagged, not mapped" to the warnings when k > 0.
void warn_untracked(NavigatorSession& s, const std::string& what, const std::string& how);

// Summary without the poses: format, frame, counts, the untracked pulse numbers (1-based), warnings.
void to_json(nlohmann::json& j, const NavigatorSession& s);

// The pulses that can be mapped, as stimulation records: tracked ones with finite responses for
// every muscle in `muscles` (all of the session's when empty; responses may also be given per pulse
// in `responses`, pulses x muscles, e.g. MEPs from EMG). didt: the recorded value; when no pulse has
// one, 1e6 A/s for all (a warning). kept[i] is the session pulse index of record i. A pulse that is
// untracked, lacks didt while others have it, or has a missing response is dropped and named in
// `dropped` (reason per pulse); nothing is dropped silently. The records are not checked for the
// >= 3 pulses a map needs (mapping::make_stimulation_records does that).
struct TrackedRecords {
  mapping::StimulationRecords records;
  std::vector<size_t> kept;
  std::vector<std::pair<size_t, std::string>> dropped;  // session pulse index, reason
  std::vector<std::string> warnings;
};
TrackedRecords tracked_records(const NavigatorSession& session, const Eigen::MatrixXd& responses = {},
                               const std::vector<std::string>& muscles = {});

}  // namespace cm::navigator
