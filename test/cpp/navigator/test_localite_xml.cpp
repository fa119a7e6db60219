// Localite XML import/export against files written here byte for byte in the published layout
// (SimNIBS utils/nnav.py: TriggerMarkerList / InstrumentMarkerList, Matrix4D data00..data33,
// ResponseValues valueA (A/us) / amplitudeA (%MSO), identity = untracked).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/input_error.h"
#include "navigator/coil_axes.h"
#include "navigator/localite_xml.h"
#include "navigator/navigator_files.h"
#include "navigator_fixtures.h"

namespace {

using namespace cm::navigator;
using namespace nav_test;

std::string trigger_marker(const Eigen::Matrix4d& T, const std::string& valueA, const std::string& amplitudeA,
                           const std::string& time, const std::string& nl) {
  return "    <TriggerMarker description=\"\" recordingTime=\"" + time + "\">" + nl + "        <ResponseValues>" + nl +
         "            <Value key=\"valueA\" response=\"" + valueA + "\"/>" + nl +
         "            <Value key=\"valueB\" response=\"0.0\"/>" + nl +
         "            <Value key=\"amplitudeA\" response=\"" + amplitudeA + "\"/>" + nl +
         "            <Value key=\"amplitudeB\" response=\"0.0\"/>" + nl + "        </ResponseValues>" + nl +
         "        <Matrix4D" + matrix4d_attributes(T) + "/>" + nl + "    </TriggerMarker>" + nl;
}

std::string trigger_file(const std::vector<std::string>& markers, const std::string& space, const std::string& nl,
                         bool bom) {
  std::string s = bom ? "\xEF\xBB\xBF" : "";
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>" + nl + "<TriggerMarkerList coordinateSpace=\"" + space + "\">" + nl;
  for (const auto& m : markers) s += m;
  return s + "</TriggerMarkerList>" + nl;
}

TEST(LocaliteXml, KnownPoseAxesUntrackedAndMissingValues) {
  for (const std::string nl : {"\n", "\r\n"})
    for (bool bom : {false, true}) {
      const std::string path = write_bytes(
          "TriggerMarkers_Coil0_20260101120000000.xml",
          trigger_file({trigger_marker(known_localite(), "83.0", "50.0", "1000", nl),
                        trigger_marker(Eigen::Matrix4d::Identity(), "80.0", "50.0", "6000", nl),  // untracked
                        trigger_marker(known_localite(), "NaN", "NaN", "11000", nl)},             // values missing
                       "RAS", nl, bom));
      const NavigatorSession s = read_localite_xml(path);
      EXPECT_EQ(s.format, "localite-trigger-markers");
      EXPECT_EQ(s.frame, "ras");
      ASSERT_EQ(s.pulses.size(), 3u);
      EXPECT_TRUE(s.pulses[0].pose.isApprox(known_simnibs(), 0)) << s.pulses[0].pose;
      EXPECT_EQ(s.pulses[0].didt, 83e6);
      EXPECT_EQ(s.pulses[0].stimulator_output, 50.0);
      EXPECT_EQ(s.pulses[0].time_ms, 1000.0);
      EXPECT_EQ(s.pulses[0].line, 3);
      EXPECT_TRUE(s.pulses[0].tracked);
      EXPECT_FALSE(s.pulses[1].tracked);
      EXPECT_TRUE(std::isnan(s.pulses[2].didt));
      EXPECT_TRUE(std::isnan(s.pulses[2].stimulator_output));
      ASSERT_EQ(s.warnings.size(), 1u);
      // Only the tracked pulse with a dI/dt becomes a record; the other two are named.
      Eigen::MatrixXd Y(3, 1);
      Y << 1.0, 2.0, 3.0;
      const TrackedRecords tr = tracked_records(s, Y, {"APB"});
      ASSERT_EQ(tr.kept.size(), 1u);
      EXPECT_EQ(tr.kept[0], 0u);
      ASSERT_EQ(tr.dropped.size(), 2u);
      EXPECT_NE(tr.dropped[0].second.find("untracked"), std::string::npos);
      EXPECT_NE(tr.dropped[1].second.find("dI/dt"), std::string::npos);
    }
}

TEST(LocaliteXml, LpsSpaceFlipsWorldXAndY) {
  Eigen::Matrix4d lps = known_localite();
  lps.row(0) *= -1;
  lps.row(1) *= -1;
  const std::string path =
      write_bytes("lps.xml", trigger_file({trigger_marker(lps, "1", "1", "0", "\n")}, "LPS", "\n", false));
  const NavigatorSession s = read_localite_xml(path);
  EXPECT_EQ(s.frame, "lps");
  EXPECT_TRUE(s.pulses[0].pose.isApprox(known_simnibs(), 0));
}

TEST(LocaliteXml, InstrumentMarkersRoundTripExactly) {
  std::vector<Eigen::Matrix4d> poses = {known_simnibs(), general_pose(0.7, {1, 2, 3}, {-41.123456789, 12.5e-3, 70.1}),
                                        general_pose(2.9, {-1, 0.2, 0.3}, {1e-9, -1e3, 3.14159265358979})};
  for (const std::string space : {"RAS", "LPS"}) {
    const std::string path = temp_dir() + "/InstrumentMarkers_" + space + ".xml";
    write_localite_instrument_markers(path, poses, {"hotspot", "grid 1", "grid <2> & \"x\""}, space);
    const NavigatorSession s = read_localite_xml(path);
    EXPECT_EQ(s.format, "localite-instrument-markers");
    ASSERT_EQ(s.pulses.size(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(s.pulses[i].pose, poses[i]) << space << " " << i;
    EXPECT_EQ(s.pulses[2].name, "grid <2> & \"x\"");
  }
  // The file holds the Localite axes: the known pose appears as x_L, y_L, z_L.
  const std::string path = temp_dir() + "/InstrumentMarkers_known.xml";
  write_localite_instrument_markers(path, {known_simnibs()});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("data00=\"0\" data01=\"0\" data02=\"1\""), std::string::npos) << text;
  EXPECT_NE(text.find("data20=\"-1\" data21=\"0\" data22=\"0\""), std::string::npos) << text;
}

void expect_error(const std::string& name, const std::string& bytes, const std::vector<std::string>& parts) {
  const std::string path = write_bytes(name, bytes);
  try {
    read_localite_xml(path);
    FAIL() << name << ": no error";
  } catch (const cm::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << name << ": " << m;
  }
}

TEST(LocaliteXml, BadInputNamesFileLineAndElement) {
  // Malformed XML: the marker is never closed.
  expect_error("malformed.xml",
               "<?xml version=\"1.0\"?>\n<TriggerMarkerList coordinateSpace=\"RAS\">\n<TriggerMarker>\n",
               {"malformed XML"});
  // A missing matrix attribute.
  std::string m = trigger_marker(known_localite(), "1", "1", "0", "\n");
  m.replace(m.find(" data23="), std::string(" data23=\"+62.00000000000000000\"").size(), "");
  expect_error("missing_attr.xml", trigger_file({m}, "RAS", "\n", false), {":10:", "data23", "<TriggerMarker> 1"});
  // A non-numeric one.
  std::string b = trigger_marker(known_localite(), "1", "1", "0", "\n");
  b.replace(b.find("data11=\"") + 8, 20, "one");
  expect_error("bad_number.xml", trigger_file({b}, "RAS", "\n", false), {"data11", "not a number"});
  // Wrong handedness: z_L mirrored (det -1), as a file written with another axis convention.
  Eigen::Matrix4d left = known_localite();
  left.col(2) *= -1;
  expect_error(
      "left_handed.xml",
      trigger_file({trigger_marker(known_localite(), "1", "1", "0", "\n"), trigger_marker(left, "1", "1", "5", "\n")},
                   "RAS", "\n", false),
      {"left-handed", ":19:", "<TriggerMarker> 2"});
  // No coordinate space, wrong root, no markers.
  expect_error(
      "no_space.xml",
      "<TriggerMarkerList>\n" + trigger_marker(known_localite(), "1", "1", "0", "\n") + "</TriggerMarkerList>\n",
      {"coordinateSpace", "--localite-frame"});
  expect_error("root.xml", "<Markers/>\n", {"<Markers>", "TriggerMarkerList"});
  expect_error("empty.xml", "<InstrumentMarkerList coordinateSpace=\"RAS\"/>\n", {"no <InstrumentMarker>"});
  // read_navigator refuses what is neither format.
  const std::string other = write_bytes("other.csv", "a,b\n1,2\n");
  EXPECT_THROW(read_navigator(other), cm::InputError);
}

TEST(CoilAxes, FlipsAreInvolutionsAndMatchTheKnownPose) {
  EXPECT_EQ(localite_to_simnibs(known_localite()), known_simnibs());
  EXPECT_EQ(simnibs_to_localite(known_simnibs()), known_localite());
  EXPECT_EQ(brainsight_to_simnibs(known_brainsight()), known_simnibs());
  EXPECT_EQ(simnibs_to_brainsight(known_simnibs()), known_brainsight());
  const Eigen::Matrix4d G = general_pose(1.1, {0.3, -2, 1}, {1, 2, 3});
  EXPECT_EQ(localite_to_simnibs(simnibs_to_localite(G)), G);
  EXPECT_EQ(brainsight_to_simnibs(simnibs_to_brainsight(G)), G);
  EXPECT_EQ(lps_ras_flip(lps_ras_flip(G)), G);
}

}  // namespace
