#include "coil/load_coil.h"

#include <cctype>

#include "coil/coil_ccd.h"
#include "coil/coil_json.h"
#include "coil/coil_nifti.h"
#include "core/input_error.h"

namespace cm::coil {

bool is_nifti_path(const std::string& path) {
  std::string lower = path;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto ends = [&](const std::string& e) {
    return lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".nii") || ends(".nii.gz");
}

std::string coil_file_extension(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Coil load_coil(const std::string& path, const TcdOptions& tcd) {
  const std::string ext = coil_file_extension(path);
  if (ext == ".nii" || ((ext == ".gz") && is_nifti_path(path))) return read_coil_nifti(path);
  if (ext == ".json") return read_coil_json(path);
  if (ext == ".ccd") return read_ccd(path);
  if (ext == ".tcd") return read_tcd(path, tcd);
  throw_input_error(path, 0,
                    "unknown coil file extension '" + ext +
                        "' (expected .json for corticomap coils, .ccd, .tcd or .nii[.gz] (A field) for SimNIBS coils)");
}

void save_coil(const std::string& path, const Coil& coil) {
  const std::string ext = coil_file_extension(path);
  if (is_nifti_path(path)) return write_coil_nifti(path, coil);
  if (coil.potential) throw_input_error(path, 0, "a sampled coil is written as .nii or .nii.gz only");
  if (ext == ".json") return write_coil_json(path, coil);
  if (ext == ".ccd") return write_ccd(path, coil);
  throw_input_error(
      path, 0, "cannot write coil files with extension '" + ext + "' (expected .json, or .ccd for dipole-only coils)");
}

}  // namespace cm::coil
