// corticomap.coil: the Coil class (also corticomap._corticomap.Coil), files and generators.
// Arrays are float64 numpy: segments (n, 7) [ax, ay, az, bx, by, bz, weight], rings (n, 8)
// [cx, cy, cz, nx, ny, nz, radius, weight], dipoles (n, 6) [px, py, pz, mx, my, mz]; mm,
// A*m^2 per ampere, weights in ampere-turns per ampere.
#include <optional>

#include "coil/coil_info.h"
#include "coil/generators.h"
#include "coil/load_coil.h"
#include "coil/measured_grid.h"
#include "convert.h"

namespace cm::py_bindings {
namespace {

using coil::Coil;
using Rows = RowMatrix;

// Rows of an (n, cols) array; None or an empty array give 0 rows.
Rows rows(const std::optional<Rows>& a, long cols, const char* name) {
  if (!a || a->size() == 0) return Rows(0, cols);
  if (a->cols() != cols)
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(cols) + ")");
  if (!a->allFinite()) throw py::value_error(std::string(name) + " contains a non-finite value");
  return *a;
}

// Name, source and dI/dt overrides shared by from_elements and the generators.
Coil finish(Coil c, const std::optional<std::string>& name, const std::optional<std::string>& source,
            std::optional<double> didt_max) {
  if (name) c.name = *name;
  if (source) c.source = *source;
  if (didt_max && !(*didt_max > 0)) throw py::value_error("didt_max must be a positive dI/dt in A/s");
  if (didt_max) c.didt_max = didt_max;
  return c;
}

Coil from_elements(const std::optional<Rows>& segments, const std::optional<Rows>& rings,
                   const std::optional<Rows>& dipoles, const std::string& name, const std::string& source,
                   std::optional<double> didt_max) {
  Coil c;
  const Rows s = rows(segments, 7, "segments"), r = rows(rings, 8, "rings"), d = rows(dipoles, 6, "dipoles");
  for (long i = 0; i < s.rows(); ++i) c.segments.push_back({s.row(i).head<3>(), s.row(i).segment<3>(3), s(i, 6)});
  for (long i = 0; i < r.rows(); ++i) {
    const Eigen::Vector3d normal = r.row(i).segment<3>(3);
    if (normal.norm() == 0) throw py::value_error("rings row " + std::to_string(i) + ": the normal is zero");
    if (!(r(i, 6) > 0)) throw py::value_error("rings row " + std::to_string(i) + ": the radius must be positive (mm)");
    c.rings.push_back({r.row(i).head<3>(), normal.normalized(), r(i, 6), r(i, 7)});
  }
  for (long i = 0; i < d.rows(); ++i) c.dipoles.push_back({d.row(i).head<3>(), d.row(i).segment<3>(3)});
  coil::validate_coil(c, "Coil.from_elements");
  return finish(c, name, source, didt_max);
}

// The elements as a read-only (n, cols) array.
template <class E, class F>
py::array element_rows(const std::vector<E>& elements, long cols, F row) {
  Rows a(long(elements.size()), cols);
  for (size_t i = 0; i < elements.size(); ++i) a.row(long(i)) = row(elements[i]);
  py::array out = py::cast(a);
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

// A generator: the naming overrides and the keyword options of its parameter struct P (and of P's bases).
template <class P, class... Bases, class F>
auto generator(F make) {
  return [make](const std::optional<std::string>& name, const std::optional<std::string>& source,
                std::optional<double> didt_max, const py::kwargs& kw) {
    P p;
    set_options(kw, static_cast<Bases&>(p)..., p);
    return finish(make(p), name, source, didt_max);
  };
}
#define CM_NAMING py::arg("name") = py::none(), py::arg("source") = py::none(), py::arg("didt_max") = py::none()

}  // namespace

void bind_coil(py::module_& m) {
  auto mod = m.def_submodule("coil", "coil models: files (.json, .ccd, .tcd), parametric generators, summaries");
  using CI = coil::CoilInfo;
  fields(CM_MEMBERS(result_class<CI>(
                        mod, "CoilInfo",
                        "coil summary (CLI `coil info --json`): name, source, element counts segments, rings, "
                        "dipoles, wire_length_mm (filaments), ampere_turn_length_mm (|weight| * length), bbox_min, "
                        "bbox_max (mm), dipole_moment_sum (A*m^2 per A), didt_max (A/s, None when unknown), notes"),
                    def_readonly, CI, name, source, segments, rings, dipoles, bbox_min, bbox_max, dipole_moment_sum,
                    didt_max, notes),
         "wire_length_mm", &CI::wire_length, "ampere_turn_length_mm", &CI::ampere_turn_length);
  py::class_<Coil> cls(mod, "Coil",
                       "A TMS coil as current elements in the coil frame (mm; +z into the head). "
                       "Weights are ampere-turns per ampere; dipole moments A*m^2 per ampere.");
  cls.def(py::init<>())
      .def_static(
          "load",
          [](const std::string& path, std::optional<int> stimulator) {
            if (stimulator && *stimulator < 0) throw py::value_error("stimulator must be >= 0");
            coil::TcdOptions t;
            if (stimulator) t.stimulator = *stimulator;
            return coil::load_coil(path, t);
          },
          py::arg("path"), py::arg("stimulator") = py::none(),
          "Loads .json (corticomap), .ccd, .tcd or .nii[.gz] A field (SimNIBS); stimulator selects one .tcd "
          "stimulator.")
      .def(
          "save", [](const Coil& c, const std::string& path) { coil::save_coil(path, c); }, py::arg("path"),
          "Saves as corticomap .json (or .ccd when the coil has only dipoles; a sampled coil as .nii[.gz]).")
      .def_static("from_elements", &from_elements, py::arg("segments") = py::none(), py::arg("rings") = py::none(),
                  py::arg("dipoles") = py::none(), py::arg("name") = "", py::arg("source") = "",
                  py::arg("didt_max") = py::none(),
                  "segments (n, 7) [ax, ay, az, bx, by, bz, w], rings (n, 8) [cx, cy, cz, nx, ny, nz, radius, w], "
                  "dipoles (n, 6) [px, py, pz, mx, my, mz]; mm, A*m^2.")
      .def_property_readonly(
          "segments",
          [](const Coil& c) {
            return element_rows(c.segments, 7, [](const auto& s) {
              Eigen::Matrix<double, 1, 7> r;
              r << s.a.transpose(), s.b.transpose(), s.weight;
              return r;
            });
          },
          "(n, 7) [ax, ay, az, bx, by, bz, weight], a copy")
      .def_property_readonly(
          "rings",
          [](const Coil& c) {
            return element_rows(c.rings, 8, [](const auto& g) {
              Eigen::Matrix<double, 1, 8> r;
              r << g.centre.transpose(), g.normal.transpose(), g.radius, g.weight;
              return r;
            });
          },
          "(n, 8) [cx, cy, cz, nx, ny, nz, radius, weight], a copy")
      .def_property_readonly(
          "dipoles",
          [](const Coil& c) {
            return element_rows(c.dipoles, 6, [](const auto& d) {
              Eigen::Matrix<double, 1, 6> r;
              r << d.position.transpose(), d.moment.transpose();
              return r;
            });
          },
          "(n, 6) [px, py, pz, mx, my, mz], a copy")
      .def_readwrite("name", &Coil::name)
      .def_readwrite("source", &Coil::source)
      .def_readwrite("didt_max", &Coil::didt_max, "A/s, or None when unknown")
      .def_readonly("notes", &Coil::notes, "what the reader did to the data")
      .def_property_readonly("element_count", &Coil::element_count)
      .def("info", &coil::coil_info, "element counts, wire length (mm), bounding box (mm), didt_max (A/s), notes")
      .def("transformed", &coil::transformed, py::arg("T"),
           "the coil moved by the rigid transform T (coil frame -> new frame)")
      .def("__repr__", [](const Coil& c) {
        return "<corticomap.Coil '" + c.name + "': " + std::to_string(c.segments.size()) + " segments, " +
               std::to_string(c.rings.size()) + " rings, " + std::to_string(c.dipoles.size()) + " dipoles>";
      });

  // Generators: the parameters and their defaults are the C++ structs', as for the CLI.
  using namespace coil;
  CM_MEMBERS(Options<ConcentricParams>(mod, "ConcentricParams", "concentric rings (mm)"), rw, ConcentricParams, layers,
             turns, inner_radius, outer_radius, layer_spacing, z);
  CM_MEMBERS(Options<SpiralParams>(mod, "SpiralParams", "an Archimedean spiral (mm)"), rw, SpiralParams, turns,
             inner_radius, outer_radius, points_per_turn, layers, layer_spacing, z);
  CM_MEMBERS(Options<Figure8Params>(mod, "Figure8Params", "a figure-of-eight (mm), wing 'rings' or 'spiral'"), rw,
             Figure8Params, wing, layers, turns, inner_radius, outer_radius, layer_spacing, separation, points_per_turn,
             z);
  Options<AngledFigure8Params>(mod, "AngledFigure8Params", "the wing inclination (deg)")
      .rw("inclination", &AngledFigure8Params::inclination);
  mod.def(
      "concentric", generator<ConcentricParams>(concentric_coil), CM_NAMING,
      options_doc<ConcentricParams>("layers x turns concentric rings (mm), layer k at z - k * layer_spacing").c_str());
  mod.def("spiral", generator<SpiralParams>(spiral_coil), CM_NAMING,
          options_doc<SpiralParams>("Archimedean spiral polyline (mm)").c_str());
  mod.def("figure8", generator<Figure8Params>(figure8_coil), CM_NAMING,
          options_doc<Figure8Params>(
              "planar figure-of-eight, wings ('rings' or 'spiral') at x = -+separation/2, opposite current sense")
              .c_str());
  mod.def("angled_figure8", generator<AngledFigure8Params, Figure8Params>(angled_figure8_coil), CM_NAMING,
          options_doc<Figure8Params, AngledFigure8Params>(
              "figure-of-eight whose wing parts beyond the wing centres are inclined upwards by `inclination` degrees")
              .c_str());
  mod.def(
      "load", [](const std::string& path) { return coil::load_coil(path); }, py::arg("path"), "Coil.load(path)");
  mod.def("import_measured", &coil::read_measured_grid, py::arg("path"), py::arg("didt"),
          "A measured E grid (CSV x,y,z,Ex,Ey,Ez in mm and V/m, or a NIfTI E image) at dI/dt `didt` (A/s) as a "
          "sampled coil (CLI `coil import-measured`; save it with Coil.save('x.nii.gz')).");
  m.attr("Coil") = cls;
}

}  // namespace cm::py_bindings
