#pragma once
// Brainsight (Rogue Research) exported text, as SimNIBS' utils/nnav.py and pyNIBS read it:
// "# Key: value" header lines (Version, Coordinate system, Units, Encoding), then tables, each
// introduced by a "# <first column>\t..." header row: "# Target Name" (targets) and "# Sample Name"
// (one row per pulse: Index, Loc. X/Y/Z, m0n0 ... m2n2, Stim. Power A, Date, Time, ...,
// EMG Peak-to-peak <k> in uV, EMG Data <k> as ';'-separated values); other tables are skipped.
// Tab-separated, "(null)" for a missing value. m{k}n{j} is component j of coil axis k, so the pose
// column k is (m{k}n0, m{k}n1, m{k}n2). Axes convert to SimNIBS by x -> -x, z -> -z (coil_axes.h).
// A "(null)" location or axis marks an untracked sample; a "(null)" peak-to-peak a missing response.
// "# Coordinate system:" NIfTI:Aligned or NIfTI:Scanner: positions are the T1's NIfTI world (used
// as is); Brainsight: its own frame, converted with the T1 header (image_frames.h); anything else
// (World, NIfTI:MNI-152, NIfTI:Talairach) is refused. Samples are read when present, else targets.
// CR LF line ends and a UTF-8 byte-order mark are accepted.
#include <string>
#include <vector>

#include "io/nifti_grid.h"
#include "navigator/navigator_session.h"

namespace cm::navigator {

struct BrainsightOptions {
  const io::NiftiGrid* t1 = nullptr;  // required for "# Coordinate system: Brainsight"
  double tolerance = 1e-3;
};

// Throws InputError naming the file, line and column for a row with a wrong field count, a bad
// number, a missing column, a non-orthonormal or left-handed axis set, or no table.
NavigatorSession read_brainsight_text(const std::string& path, const BrainsightOptions& options = {});

// Writes poses (^W T_C, SimNIBS axes, world RAS mm) as a Brainsight target list in NIfTI:Aligned
// coordinates, 17 significant digits (exact round trip). names: one per pose or empty ("1", ...).
void write_brainsight_targets(const std::string& path, const std::vector<Eigen::Matrix4d>& poses,
                              const std::vector<std::string>& names = {});

}  // namespace cm::navigator
