#pragma once
// The picked-vertex view ([Matthaeus2008] Fig. 4.1): for cortex vertex p, the pairs (x_i(p), y_i) of
// every pulse i, x the field quantity at p (exact field of the coil at the recorded pose and
// dI/dt, V/m) and y the response of the current array's muscle, as a scatter chart (vtkChartXY)
// in an overlay viewport at the lower right, plus a marker sphere at p.
#include <vtkActor.h>
#include <vtkChartXY.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "scene.h"

namespace cm::viewer {

struct PickChart {
  vtkSmartPointer<vtkRenderer> renderer;  // drawn only while a vertex is picked
  vtkSmartPointer<vtkChartXY> chart;
  vtkSmartPointer<vtkActor> marker;
  std::string quantity = "magnitude";
  std::vector<double> field, response;  // the chart's pairs (empty without records and coil)
};

// Adds the (hidden) chart viewport and marker to the scene's window.
PickChart add_pick_chart(Scene& scene, const std::string& quantity);

// Shows vertex v: marker, chart (when the scene has records and a coil) and returns the line
// "picked vertex V (x, y, z mm): NAME = value[, chart: n pulses, x from .. to ..]".
std::string show_pick(Scene& scene, PickChart& chart, int vertex);

// Redraws the chart for the current array (its muscle may have changed); no-op without a pick.
void refresh_pick(Scene& scene, PickChart& chart);

void hide_pick(Scene& scene, PickChart& chart);

// Writes the chart's pairs as CSV (columns field, response; through a temporary file).
void write_pick_csv(const PickChart& chart, const std::string& path);

}  // namespace cm::viewer
