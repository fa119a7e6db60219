// The viewer's actors and the operations that change what they show (see scene.h).
#include "scene.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/vtk_polydata.h"

namespace cm::viewer {
namespace {

constexpr double kGrey[3] = {0.72, 0.72, 0.72};
constexpr double kBackground[3] = {1.0, 1.0, 1.0};
constexpr double kAxisLength = 10.0;   // mm, trihedron arms
constexpr double kSphereRadius = 2.5;  // mm, response spheres
constexpr double kRingRadius = 5.0;    // mm, hotspot ring

vtkSmartPointer<vtkActor> actor_for(vtkAlgorithmOutput* port, vtkPolyData* data = nullptr) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if (port)
    mapper->SetInputConnection(port);
  else
    mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkScalarBarActor> scalar_bar(vtkLookupTable* lut, double x, double y) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetPosition(x, y);
  bar->SetWidth(0.07);
  bar->SetHeight(0.42);
  bar->SetMaximumWidthInPixels(90);
  bar->UnconstrainedFontSizeOn();
  for (auto* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0, 0, 0);
    p->SetFontSize(14);
    p->ItalicOff();
    p->ShadowOff();
  }
  bar->GetTitleTextProperty()->BoldOn();
  return bar;
}

// Three lines per site from the coil centre along its x, y, z axes, coloured red, green, blue.
vtkSmartPointer<vtkPolyData> trihedrons(const mapping::StimulationRecords& r) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetName("axis");
  const unsigned char rgb[3][3] = {{220, 30, 30}, {20, 170, 20}, {30, 30, 220}};
  for (const auto& T : r.poses) {
    const Eigen::Vector3d c = T.block<3, 1>(0, 3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = c + kAxisLength * T.block<3, 1>(0, k);
      const vtkIdType a = points->InsertNextPoint(c.data());
      const vtkIdType b = points->InsertNextPoint(e.data());
      const vtkIdType ids[2] = {a, b};
      lines->InsertNextCell(2, ids);
      colours->InsertNextTypedTuple(rgb[k]);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(colours);
  return poly;
}

// The coil's current elements in its own frame: segments as lines, rings as 72-gons, dipoles as
// points.
vtkSmartPointer<vtkPolyData> coil_polydata(const coil::Coil& coil) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& s : coil.segments) {
    const vtkIdType ids[2] = {points->InsertNextPoint(s.a.data()), points->InsertNextPoint(s.b.data())};
    lines->InsertNextCell(2, ids);
  }
  for (const auto& ring : coil.rings) {
    const Eigen::Vector3d n = ring.normal.normalized();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const int k = 72;
    lines->InsertNextCell(k + 1);
    vtkIdType first = -1;
    for (int i = 0; i < k; ++i) {
      const double t = 2 * M_PI * i / k;
      const Eigen::Vector3d p = ring.centre + ring.radius * (std::cos(t) * u + std::sin(t) * v);
      const vtkIdType id = points->InsertNextPoint(p.data());
      if (i == 0) first = id;
      lines->InsertCellPoint(id);
    }
    lines->InsertCellPoint(first);
  }
  for (const auto& d : coil.dipoles) {
    const vtkIdType id = points->InsertNextPoint(d.position.data());
    verts->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->SetVerts(verts);
  return poly;
}

void set_map_colours(vtkLookupTable* lut, const ColourRange& r) {
  lut->SetNumberOfTableValues(256);
  lut->SetTableRange(r.lo, r.hi);
  // Red at the floor to blue at the best value ([Matthaeus2008]'s Figs 4.9-4.12 colour order).
  if (r.best_is_maximum)
    lut->SetHueRange(0.0, 0.667);
  else
    lut->SetHueRange(0.667, 0.0);
  lut->SetSaturationRange(1, 1);
  lut->SetValueRange(1, 1);
  lut->SetBelowRangeColor(kGrey[0], kGrey[1], kGrey[2], 1);
  lut->SetAboveRangeColor(kGrey[0], kGrey[1], kGrey[2], 1);
  lut->SetUseBelowRangeColor(r.best_is_maximum);
  lut->SetUseAboveRangeColor(!r.best_is_maximum);
  lut->ForceBuild();
}

int current_muscle_column(const Scene& s) {
  return response_column(*s.data->records, parse_array_name(s.data->names[s.state.array]).muscle);
}

void update_spheres(Scene& s) {
  if (!s.spheres) return;
  const auto& r = *s.data->records;
  const int col = current_muscle_column(s);
  auto* values = vtkDoubleArray::SafeDownCast(s.sphere_poly->GetPointData()->GetScalars());
  double lo = r.responses(0, col), hi = lo;
  for (int i = 0; i < r.responses.rows(); ++i) {
    values->SetValue(i, r.responses(i, col));
    lo = std::min(lo, r.responses(i, col));
    hi = std::max(hi, r.responses(i, col));
  }
  values->Modified();
  if (!(hi > lo)) hi = lo + 1e-9;
  s.response_lut->SetTableRange(lo, hi);
  s.response_lut->ForceBuild();
  s.spheres->GetMapper()->SetScalarRange(lo, hi);
  s.response_bar->SetTitle(r.muscles[col].c_str());
}

}  // namespace

Scene build_scene(const ViewData& data, const ViewOptions& o) {
  Scene s;
  s.data = &data;
  s.state.camera = o.camera;
  s.state.head_opacity = o.head_opacity;
  s.state.cortex_opacity = o.cortex_opacity;
  s.state.floor_given = o.floor.has_value();
  if (o.floor) s.state.floor = *o.floor;
  s.state.site_given = o.site.has_value();

  s.renderer = vtkSmartPointer<vtkRenderer>::New();
  s.renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  s.renderer->SetUseDepthPeeling(1);
  s.renderer->SetMaximumNumberOfPeels(8);
  s.renderer->SetOcclusionRatio(0.0);
  s.window = vtkSmartPointer<vtkRenderWindow>::New();
  s.window->SetSize(o.width, o.height);
  s.window->SetAlphaBitPlanes(1);
  s.window->SetMultiSamples(0);
  s.window->SetWindowName("corticomap-view");
  s.window->AddRenderer(s.renderer);

  s.cortex_poly = io::polydata_from_mesh(data.cortex);
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName("map");
  scalars->SetNumberOfValues(data.cortex.vertices.rows());
  s.cortex_poly->GetPointData()->SetScalars(scalars);
  s.map_lut = vtkSmartPointer<vtkLookupTable>::New();
  s.cortex = actor_for(nullptr, s.cortex_poly);
  auto* cm = s.cortex->GetMapper();
  cm->SetLookupTable(s.map_lut);
  cm->UseLookupTableScalarRangeOn();
  cm->SetScalarModeToUsePointData();
  cm->InterpolateScalarsBeforeMappingOn();  // sharp grey / colour borders, exact at vertices
  s.cortex->GetProperty()->SetOpacity(o.cortex_opacity);
  s.renderer->AddActor(s.cortex);
  s.map_bar = scalar_bar(s.map_lut, 0.91, 0.45);
  s.renderer->AddActor2D(s.map_bar);

  auto ring = vtkSmartPointer<vtkRegularPolygonSource>::New();
  ring->SetNumberOfSides(48);
  ring->SetRadius(kRingRadius);
  ring->GeneratePolygonOff();
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputConnection(ring->GetOutputPort());
  tube->SetRadius(0.45);
  tube->SetNumberOfSides(8);
  s.hotspot = actor_for(tube->GetOutputPort());
  s.hotspot->GetProperty()->SetColor(0.05, 0.05, 0.05);
  s.renderer->AddActor(s.hotspot);

  s.region_poly = vtkSmartPointer<vtkPolyData>::New();
  s.region_poly->SetPoints(s.cortex_poly->GetPoints());
  s.region_poly->SetPolys(s.cortex_poly->GetPolys());
  auto mask = vtkSmartPointer<vtkDoubleArray>::New();
  mask->SetNumberOfValues(s.cortex_poly->GetNumberOfPoints());
  mask->Fill(0.0);
  s.region_poly->GetPointData()->SetScalars(mask);
  auto contour = vtkSmartPointer<vtkContourFilter>::New();
  contour->SetInputData(s.region_poly);
  contour->SetValue(0, 0.5);
  auto region_tube = vtkSmartPointer<vtkTubeFilter>::New();
  region_tube->SetInputConnection(contour->GetOutputPort());
  region_tube->SetRadius(0.3);
  region_tube->SetNumberOfSides(6);
  s.region = actor_for(region_tube->GetOutputPort());
  s.region->GetMapper()->ScalarVisibilityOff();
  s.region->GetProperty()->SetColor(1.0, 1.0, 1.0);
  s.region->VisibilityOff();
  s.renderer->AddActor(s.region);

  if (data.head) {
    s.head = actor_for(nullptr, io::polydata_from_mesh(*data.head));
    s.head->GetProperty()->SetColor(0.93, 0.80, 0.70);
    s.head->GetProperty()->SetOpacity(o.head_opacity);
    s.head->GetMapper()->ScalarVisibilityOff();
    s.renderer->AddActor(s.head);
  }

  if (data.records) {
    const auto& r = *data.records;
    s.sites = actor_for(nullptr, trihedrons(r));
    s.sites->GetProperty()->SetLineWidth(2.0);
    s.renderer->AddActor(s.sites);

    auto points = vtkSmartPointer<vtkPoints>::New();
    auto values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName("response");
    for (const auto& T : r.poses) {
      points->InsertNextPoint(T(0, 3), T(1, 3), T(2, 3));
      values->InsertNextValue(0.0);
    }
    s.sphere_poly = vtkSmartPointer<vtkPolyData>::New();
    s.sphere_poly->SetPoints(points);
    s.sphere_poly->GetPointData()->SetScalars(values);
    auto ball = vtkSmartPointer<vtkSphereSource>::New();
    ball->SetRadius(kSphereRadius);
    ball->SetThetaResolution(16);
    ball->SetPhiResolution(12);
    auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
    glyphs->SetInputData(s.sphere_poly);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->SetScaleModeToDataScalingOff();
    glyphs->SetColorModeToColorByScalar();
    s.spheres = actor_for(glyphs->GetOutputPort());
    s.response_lut = vtkSmartPointer<vtkLookupTable>::New();
    s.response_lut->SetHueRange(0.75, 0.15);  // violet (weak) to yellow (strong)
    s.response_lut->SetNumberOfTableValues(256);
    s.spheres->GetMapper()->SetLookupTable(s.response_lut);
    s.renderer->AddActor(s.spheres);
    s.response_bar = scalar_bar(s.response_lut, 0.01, 0.45);
    s.renderer->AddActor2D(s.response_bar);
  }

  if (data.coil) {
    s.coil = actor_for(nullptr, coil_polydata(*data.coil));
    s.coil->GetProperty()->SetColor(0.85, 0.45, 0.0);
    s.coil->GetProperty()->SetLineWidth(2.0);
    s.coil->GetProperty()->SetPointSize(3.0);
    s.coil->GetProperty()->LightingOff();
    s.coil->VisibilityOff();  // until a site is set
    s.renderer->AddActor(s.coil);
  }

  s.title = vtkSmartPointer<vtkTextActor>::New();
  s.title->GetTextProperty()->SetColor(0, 0, 0);
  s.title->GetTextProperty()->SetFontSize(18);
  s.title->SetDisplayPosition(10, o.height - 30);
  s.renderer->AddActor2D(s.title);

  if (o.site) s.state.site = *o.site;
  show_array(s, o.array.empty() ? default_array(data) : array_index(data, o.array));
  set_camera(s, o.camera);
  return s;
}

void show_array(Scene& s, int array) {
  s.state.array = array;
  const std::string& name = s.data->names[array];
  const ArrayName a = parse_array_name(name);
  if (!s.state.floor_given) s.state.floor = default_floor(a.best_is_maximum);
  const auto& values = s.data->arrays.at(name);
  auto* scalars = vtkDoubleArray::SafeDownCast(s.cortex_poly->GetPointData()->GetScalars());
  for (size_t i = 0; i < values.size(); ++i) scalars->SetValue(static_cast<vtkIdType>(i), values[i]);
  scalars->Modified();
  set_floor(s, s.state.floor);
  s.map_bar->SetTitle(name.c_str());

  const int v = current_hotspot(s);
  auto* tube = vtkTubeFilter::SafeDownCast(s.hotspot->GetMapper()->GetInputAlgorithm());
  auto* ring = vtkRegularPolygonSource::SafeDownCast(tube->GetInputAlgorithm());
  const Eigen::Vector3d n = s.data->cortex.normals.row(v).transpose();
  const Eigen::Vector3d c = s.data->cortex.vertices.row(v).transpose();  // centred: never over the vertex
  ring->SetCenter(c.data());
  ring->SetNormal(n.data());

  // The bootstrap region of this map, if the file has one.
  const std::string prefix = name + "_region";
  auto region = std::find_if(s.data->arrays.begin(), s.data->arrays.end(), [&](const auto& kv) {
    return kv.first.size() > prefix.size() && kv.first.compare(0, prefix.size(), prefix) == 0 &&
           kv.first.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
  });
  s.region->SetVisibility(region != s.data->arrays.end());
  if (region != s.data->arrays.end()) {
    auto* mask = vtkDoubleArray::SafeDownCast(s.region_poly->GetPointData()->GetScalars());
    for (size_t i = 0; i < region->second.size(); ++i) mask->SetValue(static_cast<vtkIdType>(i), region->second[i]);
    mask->Modified();
    s.region_poly->Modified();
  }

  update_spheres(s);
  if (s.data->records && !s.state.site_given) s.state.site = strongest_site(*s.data->records, current_muscle_column(s));
  set_site(s, s.state.site);
  s.title->SetInput(title_text(s).c_str());
}

void set_floor(Scene& s, double floor) {
  s.state.floor = std::clamp(floor, 1e-3, 1.0);
  const std::string& name = s.data->names[s.state.array];
  const ColourRange r = colour_range(s.data->arrays.at(name), parse_array_name(name).best_is_maximum, s.state.floor);
  set_map_colours(s.map_lut, r);
  s.map_bar->SetDrawBelowRangeSwatch(r.best_is_maximum);  // the grey side only
  s.map_bar->SetDrawAboveRangeSwatch(!r.best_is_maximum);
  s.cortex->GetMapper()->Modified();
  if (s.title) s.title->SetInput(title_text(s).c_str());
}

void set_site(Scene& s, int site) {
  if (!s.coil || !s.data->records || site < 0) return;
  const int n = static_cast<int>(s.data->records->poses.size());
  s.state.site = std::clamp(site, 0, n - 1);
  const Eigen::Matrix4d& T = s.data->records->poses[s.state.site];
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m->SetElement(i, j, T(i, j));
  s.coil->SetUserMatrix(m);
  s.coil->SetVisibility(s.state.coil_shown);
}

void set_camera(Scene& s, const std::string& name) {
  s.state.camera = name;
  double b[6];
  s.cortex_poly->GetBounds(b);
  double c[3] = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  const double side = c[0] <= 0 ? -1.0 : 1.0;  // a left hemisphere lies at x < 0
  double dir[3] = {side, 0, 0}, up[3] = {0, 0, 1};
  if (name == "medial") dir[0] = -side;
  if (name == "top") dir[0] = 0, dir[2] = 1, up[1] = 1, up[2] = 0;
  if (name == "front") dir[0] = 0, dir[1] = 1;
  if (name == "back") dir[0] = 0, dir[1] = -1;
  if (name == "hotspot") {  // from outside along the coil axis of the strongest site (or the normal)
    const int v = current_hotspot(s);
    Eigen::Vector3d out = s.data->cortex.normals.row(v).transpose();
    if (s.data->records) {
      const auto& r = *s.data->records;
      out = -r.poses[strongest_site(r, response_column(r, parse_array_name(s.data->names[s.state.array]).muscle))]
                 .block<3, 1>(0, 2);
    }
    const Eigen::Vector3d p = s.data->cortex.vertices.row(v).transpose();
    const Eigen::Vector3d u = std::abs(out.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    for (int k = 0; k < 3; ++k) b[2 * k] = p[k] - 30, b[2 * k + 1] = p[k] + 30, c[k] = p[k];
    for (int k = 0; k < 3; ++k) dir[k] = out[k], up[k] = u[k];
  }
  auto* cam = s.renderer->GetActiveCamera();
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + 500 * dir[0], c[1] + 500 * dir[1], c[2] + 500 * dir[2]);
  cam->SetViewUp(up);
  s.renderer->ResetCamera(b);
  cam->Zoom(1.35);
  s.renderer->ResetCameraClippingRange();
}

int current_hotspot(const Scene& s) { return hotspot_vertex(*s.data, s.state.array); }

void hotspot_pixel(Scene& s, int* x, int* y, bool* visible, double* mm_per_pixel) {
  s.window->Render();
  const int v = current_hotspot(s);
  const Eigen::Vector3d p = s.data->cortex.vertices.row(v).transpose();
  auto to_display = [&](const Eigen::Vector3d& q, double* out) {
    s.renderer->SetWorldPoint(q.x(), q.y(), q.z(), 1.0);
    s.renderer->WorldToDisplay();
    s.renderer->GetDisplayPoint(out);
  };
  // Image scale at the hotspot's depth: a 1 mm step along the camera's view-up lands this many pixels away.
  double up[3], d_up[3];
  s.renderer->GetActiveCamera()->GetViewUp(up);
  to_display(p + Eigen::Vector3d(up[0], up[1], up[2]).normalized(), d_up);
  double d[3];
  to_display(p, d);
  *mm_per_pixel = 1.0 / std::hypot(d_up[0] - d[0], d_up[1] - d[1]);
  // Display pixel i covers display coordinates [i, i + 1) (the focal point of a 900-pixel-wide view
  // projects to 450.0, the corner between pixels 449 and 450): the pixel is the floor, not the
  // nearest integer.
  const int px = static_cast<int>(std::floor(d[0])), py = static_cast<int>(std::floor(d[1]));
  *x = px;
  *y = s.window->GetSize()[1] - 1 - py;
  // Visible when the surface seen at that pixel (depth buffer, back to world) is within 1.5 mm.
  const double z_buffer = s.renderer->GetZ(px, py);
  s.renderer->SetDisplayPoint(d[0], d[1], z_buffer);
  s.renderer->DisplayToWorld();
  double w[4];
  s.renderer->GetWorldPoint(w);
  const Eigen::Vector3d seen = Eigen::Vector3d(w[0], w[1], w[2]) / (w[3] != 0 ? w[3] : 1.0);
  *visible = (seen - s.data->cortex.vertices.row(v).transpose()).norm() < 1.5;
}

std::string title_text(const Scene& s) {
  const std::string& name = s.data->names[s.state.array];
  const ArrayName a = parse_array_name(name);
  const ColourRange r = colour_range(s.data->arrays.at(name), a.best_is_maximum, s.state.floor);
  const int v = current_hotspot(s);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s   colour %.3g .. %.3g (floor %.3g)   hotspot %d = %.4g", name.c_str(), r.lo, r.hi,
                s.state.floor, v, s.data->arrays.at(name)[v]);
  std::string t = buf;
  if (s.data->records && s.coil && s.state.site >= 0) t += "   coil: site " + std::to_string(s.state.site);
  return t;
}

}  // namespace cm::viewer
