#include "headmodel/head_from_mri.h"

#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkImageMedian3D.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkPointData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "core/ends_with.h"
#include "core/input_error.h"
#include "headmodel/otsu_threshold.h"
#include "headmodel/surface_cleanup.h"
#include "io/nifti_header.h"
#include "io/vtk_polydata.h"

namespace cm::headmodel {
namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// Voxel count and data size from the header, before VTK allocates the image: a header of
// 30000^3 voxels is refused here, an uncompressed file shorter than its header says too.
// A count for a message: declared sizes can exceed any integer type (the header's dimensions are
// products of up to seven 16-bit values), so they are printed from the double, never cast.
std::string count_text(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", n);
  return buf;
}

void check_declared_size(const std::string& path, const io::NiftiHeader& h, size_t max_voxels) {
  if (h.spatial_voxels() > double(max_voxels))
    throw_input_error(path, 0,
                      "NIfTI header declares " + count_text(h.spatial_voxels()) + " voxels, more than the limit of " +
                          std::to_string(max_voxels) + " (headmodel --max-voxels raises it)");
  if (ends_with(path, ".nii")) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    const double size = double(f.tellg());
    if (size < h.data_bytes())
      throw_input_error(path, 0,
                        "NIfTI header declares " + count_text(h.data_bytes()) +
                            " bytes of header and image, but the file has " + count_text(size) + " (truncated?)");
  }
}

}  // namespace

MriHead head_from_mri(const std::string& path, const MriHeadOptions& o) {
  if (!ends_with(path, ".nii") && !ends_with(path, ".nii.gz"))
    throw_input_error(path, 0, "expected a NIfTI-1 image (.nii or .nii.gz)");
  if (!std::ifstream(path)) throw_input_error(path, 0, "cannot open file");
  // Checked before VTK's reader, which trusts the header (and would allocate what it declares).
  check_declared_size(path, io::read_nifti_header(path), o.max_voxels);
  if (o.median_kernel < 1 || o.median_kernel % 2 == 0)
    throw InputError("headmodel: the median kernel must be an odd number of voxels >= 1");
  require_decimation_fraction(o.decimate);
  auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  if (!reader->CanReadFile(path.c_str())) throw_input_error(path, 0, "not a NIfTI-1 file (bad header)");
  {
    io::VtkErrors errors(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    errors.throw_if_failed(path, "cannot read the NIfTI image");
  }
  vtkImageData* image = reader->GetOutput();
  if (!image || !image->GetPointData()->GetScalars() || image->GetNumberOfPoints() < 8)
    throw_input_error(path, 0, "the image holds no 3D voxel data");

  vtkSmartPointer<vtkImageData> filtered = image;
  if (o.median_kernel > 1) {
    auto median = vtkSmartPointer<vtkImageMedian3D>::New();
    median->SetInputData(image);
    median->SetKernelSize(o.median_kernel, o.median_kernel, o.median_kernel);
    median->Update();
    filtered = median->GetOutput();
  }
  MriHead r;
  if (o.threshold) {
    r.threshold = *o.threshold;
  } else {
    vtkDataArray* s = filtered->GetPointData()->GetScalars();
    std::vector<double> values(size_t(s->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i) values[size_t(i)] = s->GetComponent(i, 0);
    r.threshold = otsu_threshold(values);
  }
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(filtered);
  contour->SetValue(0, r.threshold);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  auto largest = vtkSmartPointer<vtkPolyDataConnectivityFilter>::New();
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(largest->GetOutputPort());

  // Data coordinates (index x spacing) to scanner coordinates.
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  r.frame = "voxel";
  if (reader->GetSFormMatrix() && reader->GetNIFTIHeader()->GetSFormCode() > 0) {
    matrix->DeepCopy(reader->GetSFormMatrix());
    r.frame = "sform";
  } else if (reader->GetQFormMatrix() && reader->GetNIFTIHeader()->GetQFormCode() > 0) {
    matrix->DeepCopy(reader->GetQFormMatrix());
    r.frame = "qform";
  }
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->SetMatrix(matrix);
  auto to_scanner = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  to_scanner->SetInputConnection(clean->GetOutputPort());
  to_scanner->SetTransform(transform);
  to_scanner->Update();
  r.regions = largest->GetNumberOfExtractedRegions();
  if (to_scanner->GetOutput()->GetNumberOfPolys() == 0)
    throw_input_error(path, 0, "no surface at threshold " + std::to_string(r.threshold));
  r.mesh = io::mesh_from_polydata(to_scanner->GetOutput(), path);
  r.mesh = decimate_surface(smooth_surface(r.mesh, o.smooth_iterations), o.decimate);
  orient_outward(r.mesh);
  return r;
}

}  // namespace cm::headmodel
