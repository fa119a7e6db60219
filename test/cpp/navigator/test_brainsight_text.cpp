// Brainsight text import/export against files written here in the published layout (SimNIBS
// utils/nnav.py and pyNIBS: '# ' header lines, '# Target Name' / '# Sample Name' tables,
// m{k}n{j} = component j of axis k, '(null)' for missing values, EMG traces ';'-separated).
#include <gtest/gtest.h>

#include <sstream>

#include "core/input_error.h"
#include "navigator/brainsight_text.h"
#include "navigator/navigator_files.h"
#include "navigator_fixtures.h"

namespace {

using namespace cm::navigator;
using namespace nav_test;

const char* kSampleColumns =
    "Sample Name\tSession Name\tIndex\tAssoc. Target\tLoc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\t"
    "m2n0\tm2n1\tm2n2\tDist. to Target\tTarget Error\tAngular Error\tTwist Error\tStim. Power A\tStim. Pulse Interval\t"
    "Stim. Power B\tDate\tTime\tCreation Cause\tCrosshairs Driver\tOffset\tComment\tEMG Start\tEMG End\tEMG Res.\t"
    "EMG Channels\tEMG Window Start\tEMG Window End\tEMG Peak-to-peak 1\tEMG Data 1\tEMG Peak-to-peak 2\tEMG Data 2";

std::string pose_fields(const Eigen::Matrix4d* T) {
  std::ostringstream s;
  s.precision(17);
  if (!T) {
    for (int k = 0; k < 12; ++k) s << "(null)" << (k < 11 ? "\t" : "");
    return s.str();
  }
  s << (*T)(0, 3) << '\t' << (*T)(1, 3) << '\t' << (*T)(2, 3);
  for (int axis = 0; axis < 3; ++axis)
    for (int j = 0; j < 3; ++j) s << '\t' << (*T)(j, axis);
  return s.str();
}

std::string sample_row(int i, const Eigen::Matrix4d* T, const std::string& p2p1, const std::string& p2p2) {
  return "Sample " + std::to_string(i) + "\tSession 1\t" + std::to_string(i) + "\t(null)\t" + pose_fields(T) +
         "\t(null)\t(null)\t(null)\t(null)\t55\t(null)\t(null)\t2026-01-01\t12:00:0" + std::to_string(i) +
         ".500\tTTL\tCoil\t0\t\t-20\t100\t0.333\t2\t18\t35\t" + p2p1 + "\t1.5;2.5;-3\t" + p2p2 + "\t0;1;0";
}

std::string brainsight_file(const std::string& space, const std::vector<std::string>& rows, const std::string& nl) {
  const Eigen::Matrix4d target = known_brainsight();
  std::string s =
      "# Version: 13" + nl + "# Coordinate system: " + space + nl + "# Created by: Brainsight 2.5.3" + nl +
      "# Units: millimetres, degrees, milliseconds, and microvolts" + nl + "# Encoding: UTF-8" + nl +
      "# Notes: Each column is delimited by a tab. Each value within a column is delimited by a semicolon." + nl +
      "# Target Name\tLoc. X\tLoc. Y\tLoc. Z\tm0n0\tm0n1\tm0n2\tm1n0\tm1n1\tm1n2\tm2n0\tm2n1\tm2n2" + nl + "hotspot\t" +
      pose_fields(&target) + nl + "# " + kSampleColumns + nl;
  for (const auto& r : rows) s += r + nl;
  s += "# Session Name\tSession Start\tSession End" + nl + "Session 1\t12:00:00\t12:10:00" + nl;
  return s;
}

TEST(BrainsightText, KnownPoseUntrackedMissingResponses) {
  const Eigen::Matrix4d B = known_brainsight();
  for (const std::string nl : {"\n", "\r\n"}) {
    const std::string path = write_bytes(
        "session.txt", brainsight_file("NIfTI:Aligned",
                                       {sample_row(1, &B, "812.5", "40"), sample_row(2, nullptr, "700", "30"),
                                        sample_row(3, &B, "(null)", "20"), sample_row(4, &B, "900", "10")},
                                       nl));
    const NavigatorSession s = read_brainsight_text(path);
    EXPECT_EQ(s.format, "brainsight-samples");
    EXPECT_EQ(s.frame, "nifti-world");
    EXPECT_EQ(s.coordinate_space, "NIfTI:Aligned");
    ASSERT_EQ(s.pulses.size(), 4u);
    EXPECT_EQ(s.pulses[0].pose, known_simnibs());
    EXPECT_FALSE(s.pulses[1].tracked);
    EXPECT_EQ(s.muscles, (std::vector<std::string>{"EMG1", "EMG2"}));
    EXPECT_EQ(s.pulses[0].responses, (std::vector<double>{812.5, 40}));
    EXPECT_TRUE(std::isnan(s.pulses[2].responses[0]));
    EXPECT_EQ(s.pulses[0].stimulator_output, 55);
    EXPECT_EQ(s.pulses[0].time_ms, (12 * 3600 + 1.5) * 1000);
    EXPECT_EQ(s.pulses[0].line, 10);
    const TrackedRecords tr = tracked_records(s);
    ASSERT_EQ(tr.kept, (std::vector<size_t>{0, 3}));
    EXPECT_EQ(tr.dropped.size(), 2u);
    EXPECT_EQ(tr.records.responses(1, 0), 900);
    EXPECT_EQ(tr.records.didt[0], 1e6);  // Brainsight records no dI/dt: 1 A/us for all, with a warning
    EXPECT_FALSE(tr.warnings.empty());
  }
}

TEST(BrainsightText, TargetsRoundTripExactlyAndTargetsOnlyFiles) {
  std::vector<Eigen::Matrix4d> poses = {known_simnibs(), general_pose(0.4, {2, -1, 0.5}, {-38.2, -22.7, 58.123456789})};
  const std::string path = temp_dir() + "/targets.txt";
  write_brainsight_targets(path, poses, {"hotspot", "grid 1"});
  const NavigatorSession s = read_navigator(path);
  EXPECT_EQ(s.format, "brainsight-targets");
  ASSERT_EQ(s.pulses.size(), 2u);
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(s.pulses[i].pose, poses[i]);
  EXPECT_EQ(s.pulses[1].name, "grid 1");
}

void expect_error(const std::string& bytes, const std::vector<std::string>& parts) {
  const std::string path = write_bytes("bad.txt", bytes);
  try {
    read_brainsight_text(path);
    FAIL() << "no error";
  } catch (const cm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << m;
  }
}

TEST(BrainsightText, BadInputNamesFileLineAndColumn) {
  const Eigen::Matrix4d B = known_brainsight();
  Eigen::Matrix4d left = B;
  left.col(0) *= -1;  // x mirrored: a file written in another axis convention
  expect_error(brainsight_file("NIfTI:Aligned", {sample_row(1, &B, "1", "1"), sample_row(2, &left, "1", "1")}, "\n"),
               {":11:", "left-handed"});
  std::string short_row = sample_row(1, &B, "1", "1");
  short_row.erase(short_row.rfind('\t'));
  expect_error(brainsight_file("NIfTI:Aligned", {short_row}, "\n"), {":10:", "tab-separated fields"});
  std::string bad = sample_row(1, &B, "1", "1");
  bad.replace(bad.find("\t55\t"), 4, "\tfifty\t");
  expect_error(brainsight_file("NIfTI:Aligned", {bad}, "\n"), {":10:", "Stim. Power A", "fifty"});
  expect_error(brainsight_file("World", {sample_row(1, &B, "1", "1")}, "\n"), {"World", "NIfTI:Aligned"});
  expect_error(brainsight_file("Brainsight", {sample_row(1, &B, "1", "1")}, "\n"), {"--t1"});
  expect_error("# Version: 13\n# Coordinate system: NIfTI:Aligned\n", {"no '# Sample Name'"});
}

}  // namespace
