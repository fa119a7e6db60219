// Option parsing of corticomap-view.
#include "view_options.h"

#include <boost/program_options.hpp>
#include <sstream>

#include "core/input_error.h"

namespace cm::viewer {
namespace {

namespace po = boost::program_options;

po::options_description described() {
  po::options_description o("options");
  o.add_options()("help,h", "this text")(
      "map", po::value<std::string>(), "map surface (.vtp from 'corticomap map'); also the first positional argument")(
      "head", po::value<std::string>(), "head surface, drawn translucent")(
      "stimuli", po::value<std::string>(), "stimulation records CSV: sites (trihedrons) and responses (spheres)")(
      "summary", po::value<std::string>(), "summary JSON of 'corticomap map': hotspot vertices, field quantity")(
      "coil", po::value<std::string>(),
      "coil model (.json .ccd .tcd): drawn at --site; with --stimuli also the picked-point chart")(
      "array", po::value<std::string>(), "point array to colour by (default: the first <muscle>_kendall)")(
      "floor", po::value<double>(),
      "colour floor fraction: statistics from (1 - F) x max to max (default 0.15); CoG from min to min + F x range "
      "(default 0.02)")("site", po::value<int>(),
                        "pulse (0-based row) whose coil pose is drawn (default: the strongest response)")(
      "camera", po::value<std::string>()->default_value("lateral"), "lateral|medial|top|front|back|hotspot (close-up)")(
      "screenshot", po::value<std::string>(), "render offscreen to this PNG and exit")(
      "size", po::value<std::string>()->default_value("1600x1000"), "window / image size WIDTHxHEIGHT")(
      "head-opacity", po::value<double>()->default_value(0.2), "head surface opacity (0..1)")(
      "cortex-opacity", po::value<double>()->default_value(1.0), "cortex opacity (0..1)")(
      "pick", po::value<int>(), "show the field-versus-response chart of this vertex at start")(
      "pick-csv", po::value<std::string>(), "write the --pick chart's pairs (field, response) to this CSV")(
      "quantity", po::value<std::string>(),
      "field quantity of the chart: magnitude|normal|tangential (default: the summary's)")(
      "print-hotspot-pixel", po::bool_switch(),
      "print 'hotspot_pixel X Y vertex V visible 0|1 mm_per_pixel S' (image pixel, origin top left) after "
      "rendering")("script", po::value<std::string>(),
                   "interactive: replay these key presses after the window opens (docs/viewer.md)");
  return o;
}

void check_fraction(double v, const char* what, bool allow_zero) {
  if (!(v <= 1.0 && (allow_zero ? v >= 0.0 : v > 0.0)))
    throw InputError(std::string("--") + what + ": expected a value in " + (allow_zero ? "[0, 1]" : "(0, 1]"));
}

}  // namespace

std::string view_usage() {
  std::ostringstream s;
  s << "usage: corticomap-view MAP.vtp [--head HEAD] [--stimuli STIM.csv] [--summary S.json] [--array APB_kendall]\n"
       "                       [--coil COIL] [--screenshot OUT.png --size 1600x1000] [--camera "
       "lateral|medial|top|front|back]\n"
    << described();
  return s.str();
}

ViewOptions parse_view_options(int argc, char** argv) {
  po::positional_options_description positional;
  positional.add("map", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(described()).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(e.what()) + " (see --help)");
  }
  ViewOptions o;
  if (vm.count("help")) {
    o.help = true;
    return o;
  }
  if (!vm.count("map")) throw InputError("give the map surface: corticomap-view MAP.vtp (see --help)");
  auto get = [&](const char* k) { return vm.count(k) ? vm[k].as<std::string>() : std::string(); };
  o.inputs = {get("map"), get("head"), get("stimuli"), get("summary"), get("coil")};
  o.array = get("array");
  o.screenshot = get("screenshot");
  o.quantity = get("quantity");
  o.pick_csv = get("pick-csv");
  if (!o.pick_csv.empty() && !vm.count("pick")) throw InputError("--pick-csv needs --pick VERTEX");
  o.script = get("script");
  std::istringstream tokens(o.script);
  for (std::string t; tokens >> t;) {
    const bool known =
        t.size() == 1 || t == "space" || t.rfind("click:", 0) == 0 || t.rfind("pick:", 0) == 0 ||
        t.rfind("shot:", 0) == 0 ||
        (t.rfind("wait:", 0) == 0 && t.size() > 5 && t.find_first_not_of("0123456789", 5) == std::string::npos);
    if (!known)
      throw InputError("--script: unknown token '" + t +
                       "' (expected a key, space, click:X,Y, pick:V, "
                       "shot:FILE.png or wait:MS)");
  }
  o.camera = get("camera");
  if (o.camera != "lateral" && o.camera != "medial" && o.camera != "top" && o.camera != "front" && o.camera != "back" &&
      o.camera != "hotspot")
    throw InputError("--camera " + o.camera + ": expected lateral, medial, top, front, back or hotspot");
  if (vm.count("floor")) {
    o.floor = vm["floor"].as<double>();
    check_fraction(*o.floor, "floor", false);
  }
  if (vm.count("site")) o.site = vm["site"].as<int>();
  if (vm.count("pick")) o.pick = vm["pick"].as<int>();
  o.head_opacity = vm["head-opacity"].as<double>();
  o.cortex_opacity = vm["cortex-opacity"].as<double>();
  check_fraction(o.head_opacity, "head-opacity", true);
  check_fraction(o.cortex_opacity, "cortex-opacity", true);
  o.print_hotspot_pixel = vm["print-hotspot-pixel"].as<bool>();
  const std::string size = vm["size"].as<std::string>();
  char x = 0, extra = 0;
  std::istringstream in(size);
  if (!(in >> o.width >> x >> o.height) || x != 'x' || (in >> extra) || o.width < 16 || o.height < 16 ||
      o.width > 16384 || o.height > 16384)
    throw InputError("--size " + size + ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1000 (16..16384)");
  return o;
}

}  // namespace cm::viewer
