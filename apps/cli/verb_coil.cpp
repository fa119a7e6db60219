// corticomap coil <sub-verb>: coil models.
//   coil info FILE [--json] [--stimulator K]        elements, wire length, bounding box, dI/dt max
//   coil generate --kind KIND [parameters] --out FILE.json
//   coil convert IN OUT [--stimulator K]            e.g. .tcd or .ccd -> .json, dipole .json -> .ccd,
//                [--grid-spacing H --grid-box ...]  any coil -> SimNIBS A-field .nii.gz (sampled)
//   coil import-measured --grid G --didt D --out C.nii.gz   measured E grid -> sampled coil
// Parameter names and defaults are those of lib/coil/generators.h (and corticomap.coil.*).
#include <algorithm>
#include <iostream>
#include <optional>

#include "coil/coil_info.h"
#include "coil/generators.h"
#include "coil/load_coil.h"
#include "coil/measured_grid.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"
#include "field/sampled_grid.h"
#include "verbs.h"

namespace cm::cli {
namespace {

namespace po = boost::program_options;

coil::TcdOptions tcd_options(const po::variables_map& vm) {
  return coil::tcd_options(vm.count("stimulator") ? std::optional(vm["stimulator"].as<int>()) : std::nullopt,
                           "--stimulator");
}

int run_info(const std::vector<std::string>& args) {
  po::options_description opts("coil info options");
  opts.add_options()("file", po::value<std::string>()->required(), "coil file (.json, .ccd, .tcd)")(
      "json", po::bool_switch(), "print JSON instead of text")(
      "stimulator", po::value<int>(), ".tcd only: read the elements of this stimulator (index) only");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  if (parse_options(args, "corticomap coil info FILE [--json] [--stimulator K]", opts, vm, &pos)) return 0;
  coil::CoilInfo info = coil::coil_info(coil::load_coil(vm["file"].as<std::string>(), tcd_options(vm)));
  std::cout << (vm["json"].as<bool>() ? nlohmann::json(info).dump(2) + "\n" : coil::coil_info_text(info));
  return 0;
}

int run_convert(const std::vector<std::string>& args) {
  po::options_description opts("coil convert options");
  const field::GridSpec d;
  const std::string box = std::to_string(d.min.x()) + "," + std::to_string(d.max.x()) + "," +
                          std::to_string(d.min.y()) + "," + std::to_string(d.max.y()) + "," +
                          std::to_string(d.min.z()) + "," + std::to_string(d.max.z());
  opts.add_options()("in", po::value<std::string>()->required(), "input coil file (.json, .ccd, .tcd, .nii[.gz])")(
      "out", po::value<std::string>()->required(),
      "output coil file (.json, .ccd for dipole-only coils, or .nii[.gz]: SimNIBS A field sampled on a grid)")(
      "stimulator", po::value<int>(), ".tcd only: read the elements of this stimulator (index) only")(
      "grid-spacing", po::value<double>()->default_value(d.spacing), ".nii[.gz] output: grid spacing (mm)")(
      "grid-box", po::value<std::string>()->default_value(box),
      ".nii[.gz] output: coil-frame box xmin,xmax,ymin,ymax,zmin,zmax (mm)")(
      "device", po::value<std::string>()->default_value(field::device_name(field::FieldRequest{}.device)),
      ".nii[.gz] output: where the grid is sampled (auto, cpu, opencl)");
  po::positional_options_description pos;
  pos.add("in", 1).add("out", 1);
  po::variables_map vm;
  if (parse_options(args, "corticomap coil convert IN OUT [--stimulator K] [--grid-spacing 1.5 --grid-box ...]", opts,
                    vm, &pos))
    return 0;
  OutputFiles outputs(option_paths(vm, {"in"}), option_paths(vm, {"out"}));
  const std::string out = vm["out"].as<std::string>();
  coil::Coil c = coil::load_coil(vm["in"].as<std::string>(), tcd_options(vm));
  if (coil::is_nifti_path(out) && !c.potential) {
    field::GridSpec spec;
    spec.spacing = vm["grid-spacing"].as<double>();
    require_range(spec.spacing, 0.05, 100, "--grid-spacing");
    const std::vector<double> b = option_numbers(vm, "grid-box", 6);
    spec.min = Eigen::Vector3d(b[0], b[2], b[4]);
    spec.max = Eigen::Vector3d(b[1], b[3], b[5]);
    if (!((spec.max - spec.min).minCoeff() > 0))
      throw InputError("--grid-box: expected xmin < xmax, ymin < ymax, zmin < zmax");
    const double nodes = ((spec.max - spec.min) / spec.spacing).array().ceil().cwiseMax(0).prod();
    require_count(nodes, limits::kMaxVoxels, "--grid-box / --grid-spacing: grid nodes");
    auto p = std::make_shared<coil::SampledPotential>(
        field::sample_potential(c, spec, field::parse_device(vm["device"].as<std::string>())));
    coil::Coil sampled;
    sampled.name = c.name;
    sampled.didt_max = c.didt_max;
    sampled.potential = p;
    c = sampled;
  }
  coil::save_coil(out, c);
  outputs.commit();
  return 0;
}

int run_import_measured(const std::vector<std::string>& args) {
  po::options_description opts("coil import-measured options");
  opts.add_options()("grid", po::value<std::string>()->required(),
                     "measured E in the coil frame: CSV x,y,z,Ex,Ey,Ez (mm, V/m) on a regular grid, or a NIfTI "
                     "vector image (nx, ny, nz, 3) of E with its mm affine")(
      "didt", po::value<double>()->required(), "dI/dt (A/s) at which the grid was measured")(
      "name", po::value<std::string>(), "coil name (default: the grid file)")(
      "out", po::value<std::string>()->required(), "output coil (.nii or .nii.gz: A = -E / dI/dt per ampere)");
  po::variables_map vm;
  if (parse_options(args, "corticomap coil import-measured --grid GRID.csv --didt D --out COIL.nii.gz [--name N]", opts,
                    vm))
    return 0;
  OutputFiles outputs(option_paths(vm, {"grid"}), option_paths(vm, {"out"}));
  const std::string out = vm["out"].as<std::string>();
  if (!coil::is_nifti_path(out))
    throw InputError("--out: a measured-grid coil is written as .nii or .nii.gz, got '" + out + "'");
  coil::Coil c = coil::read_measured_grid(vm["grid"].as<std::string>(), vm["didt"].as<double>());
  if (vm.count("name")) c.name = vm["name"].as<std::string>();
  coil::save_coil(out, c);
  outputs.commit();
  return 0;
}

// Copies an option into a parameter when given; rejects options the kind does not use.
struct ParamReader {
  const po::variables_map& vm;
  const std::string& kind;
  std::vector<std::string> used;
  template <class T>
  void operator()(const char* name, T& target) {
    used.push_back(name);
    if (vm.count(name)) target = vm[name].as<T>();
  }
  void finish(const std::vector<std::string>& all) {
    for (const auto& name : all)
      if (vm.count(name) && std::find(used.begin(), used.end(), name) == used.end())
        throw InputError("--" + name + " does not apply to --kind " + kind);
  }
};

int run_generate(const std::vector<std::string>& args) {
  po::options_description opts("coil generate options (defaults depend on --kind: see lib/coil/generators.h)");
  opts.add_options()("kind", po::value<std::string>()->required(), "concentric | spiral | figure8 | angled-figure8")(
      "out", po::value<std::string>()->required(), "output coil file (.json)")("layers", po::value<int>(),
                                                                               "number of layers (default 1)")(
      "turns", po::value<double>(), "rings per layer / spiral turns per layer (default 10)")(
      "inner-radius", po::value<double>(), "mm (default 5)")("outer-radius", po::value<double>(), "mm (default 25)")(
      "layer-spacing", po::value<double>(), "mm between layers, layer k at z - k*spacing (default 2)")(
      "z", po::value<double>(), "mm, plane of the first layer (default 0)")(
      "points-per-turn", po::value<int>(), "spiral and angled-figure8 polylines (default 64)")(
      "wing", po::value<std::string>(), "figure8 wings: rings | spiral (default rings)")(
      "separation", po::value<double>(), "mm between the wing centres (default 50)")(
      "inclination", po::value<double>(), "degrees, angled-figure8 outer wing parts (default 14.5)")(
      "name", po::value<std::string>(), "coil name (default: describes the parameters)")(
      "source", po::value<std::string>(), "where the parameters come from (default: the generator call)")(
      "didt-max", po::value<double>(), "A/s, the stimulator's maximal dI/dt, if known");
  po::variables_map vm;
  if (parse_options(
          args, "corticomap coil generate --kind concentric|spiral|figure8|angled-figure8 [parameters] --out FILE.json",
          opts, vm))
    return 0;
  OutputFiles outputs({}, option_paths(vm, {"out"}));
  const std::string kind = vm["kind"].as<std::string>();
  const std::vector<std::string> params = {"layers", "turns",           "inner-radius", "outer-radius", "layer-spacing",
                                           "z",      "points-per-turn", "wing",         "separation",   "inclination"};
  ParamReader read{vm, kind, {}};
  coil::Coil c;
  if (kind == "concentric") {
    coil::ConcentricParams p;
    double turns = p.turns;
    read("layers", p.layers), read("turns", turns), read("inner-radius", p.inner_radius),
        read("outer-radius", p.outer_radius), read("layer-spacing", p.layer_spacing), read("z", p.z);
    read.finish(params);
    require_count(turns, limits::kMaxCoilElements, "--turns", 1);  // before the conversion to int
    if (turns != static_cast<int>(turns)) throw InputError("--turns must be a whole number for --kind concentric");
    p.turns = static_cast<int>(turns);
    c = coil::concentric_coil(p);
  } else if (kind == "spiral") {
    coil::SpiralParams p;
    read("layers", p.layers), read("turns", p.turns), read("inner-radius", p.inner_radius),
        read("outer-radius", p.outer_radius), read("layer-spacing", p.layer_spacing), read("z", p.z),
        read("points-per-turn", p.points_per_turn);
    read.finish(params);
    c = coil::spiral_coil(p);
  } else if (kind == "figure8" || kind == "angled-figure8") {
    coil::AngledFigure8Params p;
    read("layers", p.layers), read("turns", p.turns), read("inner-radius", p.inner_radius),
        read("outer-radius", p.outer_radius), read("layer-spacing", p.layer_spacing), read("z", p.z),
        read("points-per-turn", p.points_per_turn), read("wing", p.wing), read("separation", p.separation);
    if (kind == "angled-figure8") read("inclination", p.inclination);
    read.finish(params);
    c = kind == "figure8" ? coil::figure8_coil(p) : coil::angled_figure8_coil(p);
  } else {
    throw InputError("--kind must be concentric, spiral, figure8 or angled-figure8 (got '" + kind + "')");
  }
  auto text = [&vm](const char* name) {
    return vm.count(name) ? std::optional(vm[name].as<std::string>()) : std::nullopt;
  };
  std::optional<double> didt_max;
  if (vm.count("didt-max")) didt_max = vm["didt-max"].as<double>();
  c = coil::labelled(c, text("name"), text("source"), didt_max, "--didt-max");
  const std::string out = vm["out"].as<std::string>();
  if (coil::coil_file_extension(out) != ".json") throw InputError("--out must name a .json file (got '" + out + "')");
  coil::save_coil(out, c);
  outputs.commit();
  return 0;
}

}  // namespace

int run_coil(const std::vector<std::string>& args) {
  static const char* usage =
      "usage: corticomap coil <info|generate|convert|import-measured> ...\n\n"
      "  info FILE [--json] [--stimulator K]   elements, wire length, bounding box (mm), dI/dt max\n"
      "  generate --kind KIND [...] --out F    parametric coil (concentric, spiral, figure8, angled-figure8)\n"
      "  convert IN OUT [--stimulator K]       between .json, .ccd (dipoles), from .tcd, to and from .nii.gz (A "
      "field)\n"
      "  import-measured --grid G --didt D --out C.nii.gz   a measured E grid (CSV x,y,z,Ex,Ey,Ez or NIfTI) as a "
      "coil\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "info") return run_info(rest);
  if (args[0] == "generate") return run_generate(rest);
  if (args[0] == "convert") return run_convert(rest);
  if (args[0] == "import-measured") return run_import_measured(rest);
  throw InputError("unknown coil sub-verb '" + args[0] + "' (expected info, generate, convert or import-measured)");
}

}  // namespace cm::cli
