#pragma once
// Command line of corticomap-view (see docs/viewer.md).
#include <optional>
#include <string>

#include "view_data.h"

namespace cm::viewer {

struct ViewOptions {
  ViewInputs inputs;
  std::string array;               // "" = default_array()
  std::optional<double> floor;     // colour floor fraction (view_data.h); none = per statistic
  std::optional<int> site;         // pulse whose coil pose is drawn; none = strongest response
  std::string camera = "lateral";  // lateral medial top front back
  std::string screenshot;          // PNG path: render offscreen, write, exit
  int width = 1600, height = 1000;
  double head_opacity = 0.2;
  double cortex_opacity = 1.0;
  std::optional<int> pick;           // vertex whose Fig. 4.1 chart is shown at start
  std::string pick_csv;              // write that chart's (field, response) pairs here
  std::string quantity;              // field quantity of the chart; "" = the summary's
  bool print_hotspot_pixel = false;  // print the hotspot's image pixel after rendering
  std::string script;                // interactive: key presses to replay (docs/viewer.md)
  bool help = false;
};

// Throws cm::InputError for unknown options or bad values.
ViewOptions parse_view_options(int argc, char** argv);

// The usage text (for --help).
std::string view_usage();

}  // namespace cm::viewer
