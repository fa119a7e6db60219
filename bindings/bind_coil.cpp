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

using namespace coil;
using OptRows = std::optional<RowMatrix>;
constexpr auto kSegment = std::tuple(&Segment::a, &Segment::b, &Segment::weight);
constexpr auto kRing = std::tuple(&Ring::centre, &Ring::normal, &Ring::radius, &Ring::weight);
constexpr auto kDipole = std::tuple(&Dipole::position, &Dipole::moment);

// An element member as its numbers in place: 3 for a Vector3d, 1 for a number.
inline Eigen::Map<Eigen::VectorXd> numbers_of(Eigen::Vector3d& v) { return {v.data(), 3}; }
inline Eigen::Map<Eigen::VectorXd> numbers_of(double& x) { return {&x, 1}; }

// The columns of an element: its members' numbers, one member after another along a row.
template <class E, class... M>
constexpr long width(std::tuple<M E::*...>) {
  return ((std::is_same_v<M, double> ? 1 : 3) + ...);
}

// f(numbers, first column) for each member of element e.
template <class E, class... M, class F>
void for_each_member(E& e, std::tuple<M E::*...> members, F f) {
  long col = 0;
  std::apply([&](auto... m) { ((f(numbers_of(e.*m), col), col += long(numbers_of(e.*m).size())), ...); }, members);
}

// Elements as a read-only (n, width) array.
template <class E, class... M>
py::array to_rows(std::vector<E> elements, std::tuple<M E::*...> members) {
  RowMatrix a(long(elements.size()), width(members));
  for (size_t i = 0; i < elements.size(); ++i)
    for_each_member(elements[i], members,
                    [&](auto x, long col) { a.row(long(i)).segment(col, x.size()) = x.transpose(); });
  py::array out = py::cast(a);
  out.attr("setflags")("write"_a = false);
  return out;
}

// Elements from the rows of an (n, width) array (None: none), named `name` in a wrong-shape error.
template <class E, class... M>
std::vector<E> from_rows(const OptRows& a, std::tuple<M E::*...> members, const char* name) {
  if (a && a->size() && a->cols() != width(members))
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(width(members)) + ")");
  std::vector<E> out(a ? size_t(a->size() ? a->rows() : 0) : 0);
  for (size_t i = 0; i < out.size(); ++i)
    for_each_member(out[i], members, [&](auto x, long col) { x = a->row(long(i)).segment(col, x.size()).transpose(); });
  return out;
}

Coil from_elements(const OptRows& segments, const OptRows& rings, const OptRows& dipoles, const std::string& name,
                   const std::string& source, std::optional<double> didt_max) {
  Coil c;
  c.segments = from_rows(segments, kSegment, "segments");
  c.rings = from_rows(rings, kRing, "rings");
  c.dipoles = from_rows(dipoles, kDipole, "dipoles");
  validate_coil(c, "Coil.from_elements");
  for (auto& r : c.rings) r.normal.normalize();
  return labelled(c, name, source, didt_max);
}

// A generator: the naming overrides and the keyword options of its parameter struct P (and of P's bases).
template <class P, class... Bases, class F>
auto generator(F make) {
  return [make](const std::optional<std::string>& name, const std::optional<std::string>& source,
                std::optional<double> didt_max, const py::kwargs& kw) {
    P p;
    set_options(kw, static_cast<Bases&>(p)..., p);
    return labelled(make(p), name, source, didt_max);
  };
}
#define CM_NAMING "name"_a = py::none(), "source"_a = py::none(), "didt_max"_a = py::none()

}  // namespace

void bind_coil(py::module_& m) {
  auto mod = m.def_submodule("coil", "coil models: files (.json, .ccd, .tcd), parametric generators, summaries");
  bind_result<CoilInfo>(mod);
  py::class_<Coil> cls(mod, "Coil",
                       "A TMS coil as current elements in the coil frame (mm; +z into the head). "
                       "Weights are ampere-turns per ampere; dipole moments A*m^2 per ampere.");
  cls.def(py::init<>())
      .def_static(
          "load",
          [](const std::string& path, std::optional<int> stimulator) {
            return load_coil(path, tcd_options(stimulator));
          },
          "path"_a, "stimulator"_a = py::none(),
          "Loads .json (corticomap), .ccd, .tcd or .nii[.gz] A field (SimNIBS); stimulator selects one .tcd "
          "stimulator.")
      .def(
          "save", [](const Coil& c, const std::string& path) { save_coil(path, c); }, "path"_a,
          "Saves as corticomap .json (or .ccd when the coil has only dipoles; a sampled coil as .nii[.gz]).")
      .def_static("from_elements", &from_elements, "segments"_a = py::none(), "rings"_a = py::none(),
                  "dipoles"_a = py::none(), "name"_a = "", "source"_a = "", "didt_max"_a = py::none(),
                  "segments (n, 7) [ax, ay, az, bx, by, bz, w], rings (n, 8) [cx, cy, cz, nx, ny, nz, radius, w], "
                  "dipoles (n, 6) [px, py, pz, mx, my, mz]; mm, A*m^2.")
      .def_property_readonly(
          "segments", [](const Coil& c) { return to_rows(c.segments, kSegment); },
          "(n, 7) [ax, ay, az, bx, by, bz, weight], a copy")
      .def_property_readonly(
          "rings", [](const Coil& c) { return to_rows(c.rings, kRing); },
          "(n, 8) [cx, cy, cz, nx, ny, nz, radius, weight], a copy")
      .def_property_readonly(
          "dipoles", [](const Coil& c) { return to_rows(c.dipoles, kDipole); },
          "(n, 6) [px, py, pz, mx, my, mz], a copy")
      .def_readwrite("name", &Coil::name)
      .def_readwrite("source", &Coil::source)
      .def_readwrite("didt_max", &Coil::didt_max, "A/s, or None when unknown")
      .def_readonly("notes", &Coil::notes, "what the reader did to the data")
      .def_property_readonly("element_count", &Coil::element_count)
      .def("info", &coil_info, "element counts, wire length (mm), bounding box (mm), didt_max (A/s), notes")
      .def("transformed", &transformed, "T"_a, "the coil moved by the rigid transform T (coil frame -> new frame)")
      .def("__repr__", [](const Coil& c) {
        return "<corticomap.Coil '" + c.name + "': " + std::to_string(c.segments.size()) + " segments, " +
               std::to_string(c.rings.size()) + " rings, " + std::to_string(c.dipoles.size()) + " dipoles>";
      });

  // Generators: the parameters and their defaults are the C++ structs', as for the CLI.
  bind_option_classes<ConcentricParams, SpiralParams, Figure8Params, AngledFigure8Params>(mod);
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
      "load", [](const std::string& path) { return load_coil(path); }, "path"_a, "Coil.load(path)");
  mod.def("import_measured", &read_measured_grid, "path"_a, "didt"_a,
          "A measured E grid (CSV x,y,z,Ex,Ey,Ez in mm and V/m, or a NIfTI E image) at dI/dt `didt` (A/s) as a "
          "sampled coil (CLI `coil import-measured`; save it with Coil.save('x.nii.gz')).");
  m.attr("Coil") = cls;
}

}  // namespace cm::py_bindings
