#pragma once
// The viewer's VTK scene ([Matthaeus2008] Figs 4.8-4.12): cortex coloured by a map array with a scalar
// bar, translucent head, stimulation sites as trihedrons of the coil axes (x red, y green,
// z blue, 10 mm), responses as spheres coloured by value (own scalar bar), the hotspot ring and
// the coil's current elements at one site. All coordinates mm, in the map's frame.
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "view_data.h"
#include "view_options.h"

namespace cm::viewer {

struct SceneState {
  int array = 0;
  double floor = 0.15;
  bool floor_given = false;  // --floor: kept when switching arrays; else per statistic
  int site = -1;             // -1: no coil drawn
  bool site_given = false;
  int picked = -1;
  std::string camera = "lateral";
  double head_opacity = 0.2, cortex_opacity = 1.0;
  bool coil_shown = true;  // the user's c toggle, kept when the site changes
};

struct Scene {
  const ViewData* data = nullptr;
  SceneState state;
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkPolyData> cortex_poly, sphere_poly;
  vtkSmartPointer<vtkActor> cortex, head, sites, spheres, hotspot, coil;  // null when absent
  // The bootstrap hotspot region of the shown map (array "<map>_region<c>" of corticomap map
  // --bootstrap) as a contour on the cortex; hidden when the map has none.
  vtkSmartPointer<vtkPolyData> region_poly;
  vtkSmartPointer<vtkActor> region;
  vtkSmartPointer<vtkLookupTable> map_lut, response_lut;
  vtkSmartPointer<vtkScalarBarActor> map_bar, response_bar;
  vtkSmartPointer<vtkTextActor> title;
};

// Builds every actor for the options' inputs (window not yet rendered).
Scene build_scene(const ViewData& data, const ViewOptions& options);

// Colours the cortex by data.names[array] (range from colour_range), moves the hotspot ring,
// recolours the spheres by that array's muscle and, unless --site was given, moves the coil to
// the strongest response; updates the title.
void show_array(Scene& scene, int array);

// New floor fraction for the current array.
void set_floor(Scene& scene, double floor);

// Draws the coil at pulse `site` (clamped to the records).
void set_site(Scene& scene, int site);

// lateral (a left hemisphere from -x), medial, top (+z), front (+y), back (-y): fits the cortex;
// hotspot: a 60 mm box around the hotspot seen from outside along the coil's axis at the
// strongest site (the vertex normal without records).
void set_camera(Scene& scene, const std::string& name);

// The hotspot vertex of the current array and its image pixel (origin top left), rendering
// first; visible: the depth buffer there is not (by more than ~1 mm) in front of the vertex;
// mm_per_pixel: the image scale at the vertex's depth (mm of surface per pixel across the view).
int current_hotspot(const Scene& scene);
void hotspot_pixel(Scene& scene, int* x, int* y, bool* visible, double* mm_per_pixel);

// One-line description of the current view, for the title.
std::string title_text(const Scene& scene);

}  // namespace cm::viewer
