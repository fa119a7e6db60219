#pragma once
// Coil files by extension: .json (corticomap, coil_json.h), .ccd (SimNIBS dipoles, coil_ccd.h),
// .tcd (SimNIBS JSON, coil_tcd.h), .nii/.nii.gz (SimNIBS A field, coil_nifti.h). Unknown extensions throw InputError
// listing the known ones.
#include <string>

#include "coil/coil.h"
#include "coil/coil_tcd.h"

namespace cm::coil {

// Loads any supported coil file; `tcd` selects a stimulator in .tcd files (ignored otherwise).
Coil load_coil(const std::string& path, const TcdOptions& tcd = {});

// Saves as .json or .ccd (dipoles only), or a sampled coil as .nii[.gz], chosen by the extension.
void save_coil(const std::string& path, const Coil& coil);

// Whether the path ends in .nii or .nii.gz (any case).
bool is_nifti_path(const std::string& path);

// The lower-case extension including the dot ("" when none).
std::string coil_file_extension(const std::string& path);

}  // namespace cm::coil
