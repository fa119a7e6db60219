// The picked-vertex chart (see pick_chart.h).
#include "pick_chart.h"

#include <vtkAxis.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cstdio>

#include "core/csv_table.h"
#include "core/input_error.h"

namespace cm::viewer {

PickChart add_pick_chart(Scene& s, const std::string& quantity) {
  PickChart c;
  c.quantity = quantity;
  c.renderer = vtkSmartPointer<vtkRenderer>::New();
  c.renderer->SetViewport(0.56, 0.0, 0.995, 0.46);
  c.renderer->SetBackground(0.96, 0.96, 0.96);
  c.renderer->SetInteractive(0);
  c.renderer->SetDraw(0);
  c.chart = vtkSmartPointer<vtkChartXY>::New();
  c.chart->GetTitleProperties()->SetFontSize(14);
  c.chart->GetTitleProperties()->SetColor(0, 0, 0);
  auto scene = vtkSmartPointer<vtkContextScene>::New();
  scene->AddItem(c.chart);
  auto actor = vtkSmartPointer<vtkContextActor>::New();
  actor->SetScene(scene);
  c.renderer->AddActor(actor);
  s.window->AddRenderer(c.renderer);

  auto ball = vtkSmartPointer<vtkSphereSource>::New();
  ball->SetRadius(1.5);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(ball->GetOutputPort());
  c.marker = vtkSmartPointer<vtkActor>::New();
  c.marker->SetMapper(mapper);
  c.marker->GetProperty()->SetColor(1, 1, 1);
  c.marker->VisibilityOff();
  s.renderer->AddActor(c.marker);
  return c;
}

std::string show_pick(Scene& s, PickChart& c, int v) {
  const ViewData& d = *s.data;
  if (v < 0 || v >= d.cortex.vertices.rows())
    throw InputError("pick: vertex " + std::to_string(v) + " outside 0.." +
                     std::to_string(d.cortex.vertices.rows() - 1));
  s.state.picked = v;
  const std::string& name = d.names[s.state.array];
  const double value = d.arrays.at(name)[v];
  char buf[320];
  std::snprintf(buf, sizeof buf, "picked vertex %d (%.2f, %.2f, %.2f mm): %s = %.6g", v, d.cortex.vertices(v, 0),
                d.cortex.vertices(v, 1), d.cortex.vertices(v, 2), name.c_str(), value);
  std::string line = buf;
  auto* ball = vtkSphereSource::SafeDownCast(c.marker->GetMapper()->GetInputAlgorithm());
  ball->SetCenter(d.cortex.vertices(v, 0), d.cortex.vertices(v, 1), d.cortex.vertices(v, 2));
  c.marker->VisibilityOn();
  c.field.clear();
  c.response.clear();
  if (!d.records || !d.coil) {
    c.renderer->SetDraw(0);
    return line + " (the field-versus-response chart needs --stimuli and --coil)";
  }
  const std::vector<double> x = field_at_vertex(d, v, c.quantity);
  const std::string muscle = parse_array_name(name).muscle;
  const int col = response_column(*d.records, muscle);
  auto table = vtkSmartPointer<vtkTable>::New();
  auto xs = vtkSmartPointer<vtkDoubleArray>::New();
  auto ys = vtkSmartPointer<vtkDoubleArray>::New();
  xs->SetName("field");
  ys->SetName("response");
  for (size_t i = 0; i < x.size(); ++i) {
    c.field.push_back(x[i]);
    c.response.push_back(d.records->responses(static_cast<long>(i), col));
    xs->InsertNextValue(c.field.back());
    ys->InsertNextValue(c.response.back());
  }
  table->AddColumn(xs);
  table->AddColumn(ys);
  c.chart->ClearPlots();
  auto* plot = vtkPlotPoints::SafeDownCast(c.chart->AddPlot(vtkChart::POINTS));
  plot->SetInputData(table, 0, 1);
  plot->SetColor(200, 30, 30, 255);
  plot->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  plot->SetMarkerSize(8);
  const std::string unit = c.quantity == "magnitude" ? "|E|" : c.quantity == "normal" ? "E normal" : "E tangential";
  c.chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(unit + " at the vertex (V/m)");
  c.chart->GetAxis(vtkAxis::LEFT)->SetTitle(d.records->muscles[col] + " response");
  std::snprintf(buf, sizeof buf, "vertex %d: %s = %.4g", v, name.c_str(), value);
  c.chart->SetTitle(buf);
  c.chart->RecalculateBounds();
  c.renderer->SetDraw(1);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  std::snprintf(buf, sizeof buf, "; chart: %zu pulses, %s %.4g .. %.4g V/m, %s response", x.size(), unit.c_str(), *lo,
                *hi, d.records->muscles[col].c_str());
  return line + buf;
}

void refresh_pick(Scene& s, PickChart& c) {
  if (s.state.picked >= 0) show_pick(s, c, s.state.picked);
}

void hide_pick(Scene& s, PickChart& c) {
  s.state.picked = -1;
  c.renderer->SetDraw(0);
  c.marker->VisibilityOff();
}

}  // namespace cm::viewer

namespace cm::viewer {

void write_pick_csv(const PickChart& c, const std::string& path) {
  if (c.field.empty()) throw InputError("--pick-csv: no chart data (needs --pick, --stimuli and --coil)");
  std::vector<std::vector<double>> rows;
  for (size_t i = 0; i < c.field.size(); ++i) rows.push_back({c.field[i], c.response[i]});
  write_csv(path, {"field", "response"}, rows, 12);
}

}  // namespace cm::viewer
