#pragma once
// Virtual head outline from an MRI ([Matthaeus2008] §3.3.2): median filter against noise, threshold
// (Otsu's when none is given, otsu_threshold.h), iso-surface at the threshold (flying edges, the
// marching-cubes family [91]), keep the largest connected surface (the throat, ear canals and CSF
// give small separate surfaces), optional smoothing and decimation, outward normals.
// Coordinates: scanner mm, from the file's sform (when its code is > 0), else its qform, else
// voxel index x pixdim, as VTK's vtkNIFTIImageReader reports them.
#include <optional>
#include <string>

#include "core/describe.h"
#include "core/limits.h"
#include "core/triangle_mesh.h"

namespace cm::headmodel {

struct MriHeadOptions {
  std::optional<double> threshold;         // in the image's intensity units; empty: Otsu
  int median_kernel = 3;                   // voxels per side (odd); 1 switches the median filter off
  int smooth_iterations = 0;               // windowed-sinc iterations; 0: no smoothing
  double decimate = 0;                     // fraction of triangles to remove, [0, 1)
  size_t max_voxels = limits::kMaxVoxels;  // larger images are refused before any voxel is read
};

struct MriHead {
  TriangleMesh mesh;
  double threshold = 0;
  int regions = 0;
  std::string frame;
};
CM_DESCRIBE(MriHead, "a head surface from an MRI (scanner mm)",
            (
                vertices, [](const MriHead& h) { return h.mesh.vertices; }, "(N, 3) mm"),
            (
                faces, [](const MriHead& h) { return h.mesh.faces; }, "(F, 3)"),
            (
                normals, [](const MriHead& h) { return h.mesh.normals; }, "(N, 3) outward unit"),
            (threshold, "the intensity threshold used"),
            (regions, "connected surfaces found before keeping the largest"), (frame, "'sform', 'qform' or 'voxel'"))

// Throws InputError naming the file when it is not a readable NIfTI-1 file (.nii / .nii.gz), its
// header declares more than max_voxels voxels (or, uncompressed, more data than the file holds;
// checked from the header before the image is allocated), the threshold leaves no surface, or an
// option is out of range.
MriHead head_from_mri(const std::string& path, const MriHeadOptions& options = {});

}  // namespace cm::headmodel
