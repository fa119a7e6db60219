#include "io/nifti_file.h"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkPointData.h>

#include <algorithm>

#include "core/input_error.h"
#include "core/output_files.h"
#include "io/vtk_polydata.h"

namespace cm::io {

void write_nifti(const std::string& path, const std::vector<double>& values, const std::array<double, 3>& origin,
                 const std::array<double, 3>& spacing, const std::array<int, 3>& dims) {
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1) throw_input_error(path, 0, "grid dimensions must be >= 1");
  if (spacing[0] <= 0 || spacing[1] <= 0 || spacing[2] <= 0) throw_input_error(path, 0, "grid spacing must be > 0 mm");
  const size_t n = size_t(dims[0]) * dims[1] * dims[2];
  if (values.size() != n)
    throw_input_error(
        path, 0, "grid holds " + std::to_string(values.size()) + " values, expected nx*ny*nz = " + std::to_string(n));
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(0, 0, 0);  // the offset goes into the qform/sform, which VTK applies after spacing
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("map");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(n));
  std::copy(values.begin(), values.end(), scalars->GetPointer(0));
  image->GetPointData()->SetScalars(scalars);
  vtkNew<vtkMatrix4x4> affine;  // VTK data coordinates (i sx, j sy, k sz) -> mm
  for (int k = 0; k < 3; ++k) affine->SetElement(k, 3, origin[k]);
  write_output(path, [&](const std::string& tmp) {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(image);
    writer->SetQFormMatrix(affine);
    writer->SetSFormMatrix(affine);
    writer->SetDescription("corticomap map");
    VtkErrors errors(writer);
    writer->Write();
    errors.throw_if_failed(path, "cannot write NIfTI file (is the folder writable?)");
  });
}

}  // namespace cm::io
