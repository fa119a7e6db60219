// corticomap-view: the desktop viewer of motor maps ([Matthaeus2008] Figs 4.1, 4.8-4.12). See
// docs/viewer.md. Debian's VTK 9.1 renders through GLX (X11) only, also offscreen, so without a
// DISPLAY the viewer runs itself again under xvfb-run (a virtual X server).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "interaction.h"
#include "mapping/field_matrix.h"
#include "pick_chart.h"
#include "scene.h"
#include "view_data.h"
#include "view_options.h"

namespace {

// Without an X display: exec "xvfb-run -n N -a -s '-screen 0 WxHx24' <this program> <args>"; returns
// only when that fails.
int rerun_under_xvfb(int argc, char** argv, const cm::viewer::ViewOptions& o) {
  const std::string screen =
      "-screen 0 " + std::to_string(std::max(o.width, 1280)) + "x" + std::to_string(std::max(o.height, 1024)) + "x24";
  char self[4096] = {0};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);  // xvfb-run's /proc/self is a shell
  // -a searches upwards from -n for a free server number (and retries when Xvfb fails to start);
  // a pid-derived start keeps parallel runs (tests, demo) apart.
  std::vector<std::string> args = {"xvfb-run",
                                   "-n",
                                   std::to_string(100 + getpid() % 800),
                                   "-a",
                                   "-s",
                                   screen,
                                   n > 0 ? std::string(self, n) : std::string(argv[0])};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> c_args;
  for (auto& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  setenv("CORTICOMAP_VIEW_UNDER_XVFB", "1", 1);
  execvp("xvfb-run", c_args.data());
  std::cerr << "corticomap-view: no X display (DISPLAY is unset) and xvfb-run could not be started; VTK on "
               "this system renders through X11, also offscreen: install xvfb or set DISPLAY\n";
  return 1;
}

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cm::viewer;
  try {
    const ViewOptions o = parse_view_options(argc, argv);
    if (o.help) {
      std::cout << view_usage();
      return 0;
    }
    // Inputs are read before any X11 work, so bad input fails fast and the same way everywhere.
    const ViewData data = load_view_data(o.inputs);
    if (!o.array.empty()) array_index(data, o.array);
    if (o.site && (!data.records || *o.site < 0 || *o.site >= static_cast<int>(data.records->poses.size())))
      throw cm::InputError("--site " + std::to_string(*o.site) + ": needs --stimuli and a row in 0.." +
                           (data.records ? std::to_string(data.records->poses.size() - 1) : std::string("n-1")));
    if (o.pick && (*o.pick < 0 || *o.pick >= data.cortex.vertices.rows()))
      throw cm::InputError("--pick " + std::to_string(*o.pick) + ": expected a vertex in 0.." +
                           std::to_string(data.cortex.vertices.rows() - 1));
    if (!o.quantity.empty()) cm::mapping::parse_field_quantity(o.quantity);
    if (!have_display()) {
      if (std::getenv("CORTICOMAP_VIEW_UNDER_XVFB")) {
        std::cerr << "corticomap-view: xvfb-run gave no DISPLAY\n";
        return 1;
      }
      if (o.screenshot.empty() && o.script.empty()) {  // an invisible window nobody could close
        std::cerr << "corticomap-view: no X display (DISPLAY is unset): use --screenshot OUT.png, or --script "
                     "with a final q, or run on a desktop\n";
        return 1;
      }
      return rerun_under_xvfb(argc, argv, o);
    }

    Scene scene = build_scene(data, o);
    const std::string quantity = o.quantity.empty() ? summary_quantity(data) : o.quantity;
    PickChart chart = add_pick_chart(scene, quantity);
    if (o.pick) std::cout << show_pick(scene, chart, *o.pick) << std::endl;
    if (!o.pick_csv.empty()) write_pick_csv(chart, o.pick_csv);
    if (!o.screenshot.empty()) {
      scene.window->SetOffScreenRendering(1);
      scene.window->Render();
      if (o.print_hotspot_pixel) {
        int x = 0, y = 0;
        bool visible = false;
        double mm_per_pixel = 0;
        hotspot_pixel(scene, &x, &y, &visible, &mm_per_pixel);
        std::cout << "hotspot_pixel " << x << " " << y << " vertex " << current_hotspot(scene) << " visible " << visible
                  << " mm_per_pixel " << mm_per_pixel << std::endl;
      }
      write_png(scene.window, o.screenshot);
      const std::string& name = data.names[scene.state.array];
      const ColourRange r =
          colour_range(data.arrays.at(name), parse_array_name(name).best_is_maximum, scene.state.floor);
      std::printf("wrote %s: %s, colour range %.9g .. %.9g, hotspot vertex %d\n", o.screenshot.c_str(), name.c_str(),
                  r.lo, r.hi, current_hotspot(scene));
      return 0;
    }
    return run_interactive(scene, chart, o.script);
  } catch (const cm::InputError& e) {
    std::cerr << "corticomap-view: " << e.what() << std::endl;
    return 2;
  }
}
