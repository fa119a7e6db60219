#include "io/vtk_polydata.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTriangleFilter.h>

#include <cctype>
#include <cstdio>

#include "core/input_error.h"

namespace cm::io {

namespace {

// Every cell of `cells` refers to an existing point: vtkTriangleFilter reads the points of each
// cell unchecked, so a file whose connectivity outruns its points would crash it (fuzz_vtp found
// a Piece with NumberOfPoints="0" and four triangles).
void require_cells_refer_to_points(vtkCellArray* cells, vtkIdType n_points, const char* kind,
                                   const std::string& source) {
  if (!cells || cells->GetNumberOfCells() == 0) return;
  if (!cells->IsValid()) throw_input_error(source, 0, std::string(kind) + ": offsets do not describe the connectivity");
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  if (connectivity->GetNumberOfTuples() == 0) return;
  double range[2];
  connectivity->GetRange(range, 0);
  if (range[0] >= 0 && range[1] < static_cast<double>(n_points)) return;
  const auto id = [](double v) { return std::to_string(static_cast<long long>(v)); };
  throw_input_error(source, 0,
                    std::string(kind) + " refer to point ids " + id(range[0]) + " to " + id(range[1]) +
                        (n_points == 0 ? std::string(" but the file has no points")
                                       : ", expected 0 to " + id(static_cast<double>(n_points - 1)) +
                                             " (the file has " + id(static_cast<double>(n_points)) + " points)"));
}

}  // namespace

TriangleMesh mesh_from_polydata(vtkPolyData* polydata, const std::string& source) {
  const vtkIdType n_points = polydata->GetNumberOfPoints();
  require_cells_refer_to_points(polydata->GetPolys(), n_points, "polygons", source);
  require_cells_refer_to_points(polydata->GetStrips(), n_points, "triangle strips", source);
  require_cells_refer_to_points(polydata->GetVerts(), n_points, "vertices", source);
  require_cells_refer_to_points(polydata->GetLines(), n_points, "lines", source);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(polydata);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* tri = triangulate->GetOutput();
  TriangleMesh mesh;
  mesh.vertices.resize(n_points, 3);
  for (vtkIdType i = 0; i < n_points; ++i) polydata->GetPoint(i, &mesh.vertices(i, 0));
  // vtkTriangleFilter keeps the input points and their order, so face indices refer to them.
  vtkCellArray* polys = tri->GetPolys();
  mesh.faces.resize(polys->GetNumberOfCells(), 3);
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  for (long f = 0; polys->GetNextCell(ids); ++f) {
    if (ids->GetNumberOfIds() != 3) throw_input_error(source, 0, "triangulation left a non-triangle cell");
    for (int k = 0; k < 3; ++k) mesh.faces(f, k) = static_cast<int>(ids->GetId(k));
  }
  if (tri->GetNumberOfPoints() != n_points) throw_input_error(source, 0, "triangulation changed the point set");
  return mesh;
}

vtkSmartPointer<vtkPolyData> polydata_from_mesh(const TriangleMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.vertices.rows());
  for (long i = 0; i < mesh.vertices.rows(); ++i) points->SetPoint(i, &mesh.vertices(i, 0));
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.faces.rows(), 3 * mesh.faces.rows());
  for (long f = 0; f < mesh.faces.rows(); ++f) {
    const vtkIdType ids[3] = {mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetPolys(polys);
  if (mesh.normals.rows() == mesh.vertices.rows() && mesh.normals.rows() > 0) {
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(mesh.normals.rows());
    for (long i = 0; i < mesh.normals.rows(); ++i) normals->SetTypedTuple(i, &mesh.normals(i, 0));
    polydata->GetPointData()->SetNormals(normals);
  }
  return polydata;
}

namespace {

// A VTK message without the "ERROR: In file, line N" line VTK puts first and without object
// addresses ("vtkSTLReader (0x55d0...): ").
std::string clean(std::string m) {
  const size_t nl = m.find('\n');
  const std::string head = m.substr(0, nl);
  if (head.find("In ") != std::string::npos && head.find(", line ") != std::string::npos)
    m = nl == std::string::npos ? "" : m.substr(nl + 1);
  for (size_t at; (at = m.find(" (0x")) != std::string::npos;) {
    const size_t close = m.find(')', at);
    if (close == std::string::npos) break;
    m.erase(at, close + 1 - at);
  }
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  return m;
}

// Outside a VtkErrors scope: each VTK error or warning becomes one line on stderr.
class LineWindow : public vtkOutputWindow {
 public:
  static LineWindow* New();
  vtkTypeMacro(LineWindow, vtkOutputWindow);
  void DisplayText(const char* t) override { line("VTK", t); }
  void DisplayErrorText(const char* t) override { line("VTK error", t); }
  void DisplayWarningText(const char* t) override { line("VTK warning", t); }
  void DisplayGenericWarningText(const char* t) override { line("VTK warning", t); }
  void DisplayDebugText(const char*) override {}

 private:
  static void line(const char* kind, const char* t) {
    if (t) std::fprintf(stderr, "corticomap: %s: %s\n", kind, clean(t).c_str());
  }
};
vtkStandardNewMacro(LineWindow);

class CaptureWindow : public vtkOutputWindow {
 public:
  static CaptureWindow* New();
  vtkTypeMacro(CaptureWindow, vtkOutputWindow);
  void DisplayText(const char* t) override { note(t, false); }
  void DisplayErrorText(const char* t) override { note(t, true); }
  // VTK's readers report some data errors only as warnings ("Error reading ascii data").
  void DisplayWarningText(const char* t) override { note(t, mentions_error(t)); }
  void DisplayGenericWarningText(const char* t) override { note(t, mentions_error(t)); }
  void DisplayDebugText(const char*) override {}
  int errors = 0;
  std::string first_error, first;  // without the "ERROR: In file, line N" line VTK puts first

 private:
  static bool mentions_error(const char* t) {
    std::string s = t ? t : "";
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s.find("error") != std::string::npos;
  }
  void note(const char* t, bool is_error) {
    if (!t) return;
    if (first.empty()) first = clean(t);
    if (is_error && ++errors == 1) first_error = clean(t);
  }
};
vtkStandardNewMacro(CaptureWindow);

}  // namespace

void route_vtk_messages() {
  vtkOutputWindow::SetInstance(vtkSmartPointer<LineWindow>::New());
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkErrors::VtkErrors(vtkAlgorithm* algorithm) : algorithm_(algorithm) {
  previous_ = vtkOutputWindow::GetInstance();
  capture_ = vtkSmartPointer<CaptureWindow>::New();
  vtkOutputWindow::SetInstance(capture_);
  previous_verbosity_ = vtkLogger::GetCurrentVerbosityCutoff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkErrors::~VtkErrors() {
  vtkOutputWindow::SetInstance(previous_);
  vtkLogger::SetStderrVerbosity(vtkLogger::ConvertToVerbosity(previous_verbosity_));
}

void VtkErrors::throw_if_failed(const std::string& source, const std::string& what) const {
  const auto* c = static_cast<const CaptureWindow*>(capture_.Get());
  if (c->errors == 0 && (!algorithm_ || algorithm_->GetErrorCode() == 0)) return;
  const std::string& message = c->first_error.empty() ? c->first : c->first_error;
  throw_input_error(source, 0, what + (message.empty() ? "" : " (VTK: " + message + ")"));
}

}  // namespace cm::io
