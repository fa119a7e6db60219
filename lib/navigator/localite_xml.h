#pragma once
// Localite TMS Navigator XML (the published layout SimNIBS' utils/nnav.py reads and writes):
//   TriggerMarkers_Coil<k>_<date>.xml: <TriggerMarkerList coordinateSpace="RAS|LPS"> with one
//     <TriggerMarker description=".." recordingTime="ms"> per pulse holding
//     <ResponseValues><Value key="valueA" response="dI/dt in A/us"/><Value key="amplitudeA"
//     response="stimulator output %MSO"/>...</ResponseValues> and <Matrix4D data00=".." ... data33="..">
//     (row r, column c = data<r><c>: the coil pose in Localite's coil axes, mm).
//   InstrumentMarkers<date>.xml: <InstrumentMarkerList coordinateSpace=".."> with
//     <InstrumentMarker><Marker description=".."><Matrix4D .../></Marker></InstrumentMarker>.
// A Matrix4D equal to the identity marks an untracked coil (pulse kept, tracked = false). Poses are
// converted to SimNIBS coil axes (coil_axes.h) and to world RAS by the frame option:
//   auto: the file's coordinateSpace (RAS: world as is; LPS: x, y negated); an error when absent;
//   ras / lps: override; image: Localite's image frame from the T1 header (image_frames.h).
// Parsing uses pugixml; errors name the file, the line and the element or attribute.
#include <string>
#include <vector>

#include "io/nifti_grid.h"
#include "navigator/navigator_session.h"

namespace cm::navigator {

enum class LocaliteFrame { Auto, Ras, Lps, Image };
std::string localite_frame_name(LocaliteFrame f);  // "auto", "ras", "lps", "image"
LocaliteFrame parse_localite_frame(const std::string& name);

struct LocaliteOptions {
  LocaliteFrame frame = LocaliteFrame::Auto;
  const io::NiftiGrid* t1 = nullptr;  // required for frame image
  double tolerance = 1e-3;            // orthonormality of the rotation part
};

// Throws InputError for malformed XML, an unknown root element, a missing or non-numeric
// data<rc> attribute, a rotation that is not orthonormal or is left-handed (a mirrored axis), or a
// non-numeric valueA/amplitudeA other than NaN.
NavigatorSession read_localite_xml(const std::string& path, const LocaliteOptions& options = {});

// Writes poses (^W T_C, SimNIBS axes, world RAS mm) as an InstrumentMarkerList in coordinateSpace
// "RAS" or "LPS", values with 17 significant digits so reading it back is exact. names: one per
// pose or empty (then "1", "2", ...). Through a temporary file.
void write_localite_instrument_markers(const std::string& path, const std::vector<Eigen::Matrix4d>& poses,
                                       const std::vector<std::string>& names = {},
                                       const std::string& coordinate_space = "RAS");

}  // namespace cm::navigator
