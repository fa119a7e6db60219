#pragma once
// One entry point for navigator files: read_navigator picks the reader from the content (an XML
// document: Localite, localite_xml.h; "# " header lines: Brainsight, brainsight_text.h) and
// write_navigator_targets writes poses for a navigator to load (targets, grids, a map's hotspot).
// ANT visor2 (.mrk JSON as SimNIBS writes it) and InVesalius markers are not read: see docs/formats.md.
#include <string>
#include <vector>

#include "core/option_table.h"
#include "navigator/brainsight_text.h"
#include "navigator/localite_xml.h"

namespace cm::navigator {

struct NavigatorImportOptions {
  LocaliteFrame localite_frame = LocaliteFrame::Auto;
  std::string t1;           // T1 NIfTI the session was navigated on (for the image/Brainsight frames)
  double tolerance = 1e-3;  // orthonormality of the coil axes
};
inline auto options(const NavigatorImportOptions*) {
  using O = NavigatorImportOptions;
  return option_table<O>(
      "NavigatorImportOptions",
      choice("localite_frame", &O::localite_frame, parse_localite_frame, localite_frame_name,
             "auto (the file's coordinateSpace), ras, lps or image"),
      option("t1", &O::t1, "the T1 NIfTI navigated on (for the image and Brainsight frames)"),
      option("tolerance", &O::tolerance, "of the rigidity checks (orthonormality of the coil axes)"));
}

// Throws InputError for an unreadable file or one that is neither format.
NavigatorSession read_navigator(const std::string& path, const NavigatorImportOptions& options = {});

// localite: Localite InstrumentMarkers XML (coordinateSpace RAS); brainsight: Brainsight target list.
enum class NavigatorFormat { Localite, Brainsight };
std::string navigator_format_name(NavigatorFormat f);  // "localite", "brainsight"
NavigatorFormat parse_navigator_format(const std::string& name);

void write_navigator_targets(const std::string& path, NavigatorFormat format, const std::vector<Eigen::Matrix4d>& poses,
                             const std::vector<std::string>& names = {});

}  // namespace cm::navigator
