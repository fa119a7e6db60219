#include "io/vtp_file.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>

#include "core/input_error.h"
#include "core/output_files.h"
#include "io/per_vertex_normals.h"
#include "io/vtk_polydata.h"

namespace cm::io {

void write_vtp(const std::string& path, const TriangleMesh& mesh, const PointArrays& arrays) {
  validate_mesh(mesh, path);
  TriangleMesh with_normals = mesh;
  if (with_normals.normals.rows() != mesh.vertices.rows())
    with_normals.normals = per_vertex_normals(mesh.vertices, mesh.faces);
  vtkSmartPointer<vtkPolyData> polydata = polydata_from_mesh(with_normals);
  const size_t n = static_cast<size_t>(mesh.vertices.rows());
  for (const auto& [name, values] : arrays) {
    if (name == "Normals")
      throw_input_error(path, 0, "point array name \"Normals\" is reserved for the vertex normals");
    if (values.size() != n && values.size() != 3 * n)
      throw_input_error(path, 0,
                        "point array \"" + name + "\" has " + std::to_string(values.size()) +
                            " values (expected one or three per vertex: " + std::to_string(n) + " or " +
                            std::to_string(3 * n) + ")");
    vtkNew<vtkDoubleArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(values.size() == n ? 1 : 3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    polydata->GetPointData()->AddArray(array);
  }
  write_output(path, [&](const std::string& tmp) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(polydata);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    VtkErrors errors(writer);
    const int ok = writer->Write();
    errors.throw_if_failed(path, "cannot write .vtp file (is the folder writable?)");
    if (!ok) throw_input_error(path, 0, "cannot write .vtp file (is the folder writable?)");
  });
}

PointArrays read_vtp_arrays(const std::string& path, long* n_points) {
  if (!std::ifstream(path, std::ios::binary))
    throw_input_error(path, 0, "cannot open .vtp file (does it exist and is it readable?)");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  VtkErrors errors(reader);
  reader->Update();
  errors.throw_if_failed(path, "cannot read .vtp file (expected VTK XML polydata)");
  if (n_points) *n_points = static_cast<long>(reader->GetOutput()->GetNumberOfPoints());
  vtkPointData* pd = reader->GetOutput()->GetPointData();
  PointArrays arrays;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = pd->GetArray(i);
    if (!a || !a->GetName() || a == pd->GetNormals()) continue;
    std::vector<double>& values = arrays[a->GetName()];
    const int nc = a->GetNumberOfComponents();
    values.resize(static_cast<size_t>(a->GetNumberOfTuples()) * nc);
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
      for (int c = 0; c < nc; ++c) values[t * nc + c] = a->GetComponent(t, c);
  }
  return arrays;
}

}  // namespace cm::io
