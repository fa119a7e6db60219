#pragma once
// Parametric coil geometries (pure functions; mm, degrees). Coil frame as in coil.h: windings in
// the plane z (default 0) and below, +z towards the head. Positive weight = 1 ampere-turn per
// ampere. Parameters are checked; bad values throw InputError naming the parameter.
// Used for the coils of [Matthaeus2008] §4.4.2 (MCF-75, MCF-B65, MagStim-70, MC-B70; coils/*.json).
#include <optional>
#include <string>

#include "coil/coil.h"
#include "core/option_table.h"

namespace cm::coil {

// The option table of a layered winding P (ConcentricParams, SpiralParams): its own options, then
// the radii and layers both have.
template <class P, class... Own>
auto layered_winding_options(const char* name, Own... own) {
  return option_table<P>(name, own..., option("inner_radius", &P::inner_radius, "mm"),
                         option("outer_radius", &P::outer_radius, "mm"),
                         option("layers", &P::layers, "number of layers"),
                         option("layer_spacing", &P::layer_spacing, "mm between layers, layer k at z - k*spacing"),
                         option("z", &P::z, "mm, plane of the first layer"));
}

// `layers` layers of `turns` concentric rings about the z axis, counter-clockwise about +z.
// Radii equally spaced from inner_radius to outer_radius (turns == 1: inner_radius only);
// layer k at z - k * layer_spacing ([Matthaeus2008] §4.4.2.1: layers at z = 0, -6, -12 mm).
struct ConcentricParams {
  int layers = 1;
  int turns = 10;
  double inner_radius = 5.0;
  double outer_radius = 25.0;
  double layer_spacing = 2.0;
  double z = 0.0;
};
inline auto options(const ConcentricParams*) {
  return layered_winding_options<ConcentricParams>("ConcentricParams",
                                                   option("turns", &ConcentricParams::turns, "rings per layer"));
}
Coil concentric_coil(const ConcentricParams& p);

// Archimedean spiral r(t) = inner_radius + (outer_radius - inner_radius) * t / (2 pi turns),
// t in [0, 2 pi turns], counter-clockwise about +z, as a polyline of points_per_turn segments per
// turn (round(turns * points_per_turn) in all); `layers` copies at z - k * layer_spacing.
struct SpiralParams {
  double turns = 10.0;
  double inner_radius = 5.0;
  double outer_radius = 25.0;
  int points_per_turn = 64;
  int layers = 1;
  double layer_spacing = 2.0;
  double z = 0.0;
};
inline auto options(const SpiralParams*) {
  using P = SpiralParams;
  return layered_winding_options<P>("SpiralParams", option("turns", &P::turns, "spiral turns per layer"),
                                    option("points_per_turn", &P::points_per_turn, "polyline segments per turn"));
}
Coil spiral_coil(const SpiralParams& p);

// Planar figure-of-eight: two wings (wing = "rings": concentric rings as concentric_coil;
// "spiral": spiral_coil) centred at x = -separation/2 and +separation/2, y = 0. The left wing is
// the mirror image (x -> -x) of the right one, so its current runs the opposite way round: the
// right wing counter-clockwise about +z, the left clockwise; under the centre both currents flow
// along -y (as in SimNIBS' Magstim_70mm_Fig8.ccd, whose right-wing dipoles point along +z).
struct Figure8Params {
  std::string wing = "rings";
  int layers = 1;
  double turns = 10.0;
  double inner_radius = 5.0;
  double outer_radius = 25.0;
  double layer_spacing = 2.0;
  double separation = 50.0;  // distance of the wing centres
  int points_per_turn = 64;  // spiral wings only
  double z = 0.0;
};
inline auto options(const Figure8Params*) {
  using P = Figure8Params;
  return option_table<P>("Figure8Params", option("wing", &P::wing, "wings: rings | spiral"),
                         option("layers", &P::layers, "number of layers"),
                         option("turns", &P::turns, "rings / spiral turns per layer"),
                         option("inner_radius", &P::inner_radius, "mm"), option("outer_radius", &P::outer_radius, "mm"),
                         option("layer_spacing", &P::layer_spacing, "mm between layers, layer k at z - k*spacing"),
                         option("separation", &P::separation, "mm between the wing centres"),
                         option("points_per_turn", &P::points_per_turn, "spiral wings' polyline segments per turn"),
                         option("z", &P::z, "mm, plane of the first layer"));
}
Coil figure8_coil(const Figure8Params& p);

// Angled figure-of-eight ([Matthaeus2008] §4.4.2.3, Fig. 4.6A): the figure-of-eight above with every wing
// point beyond its wing centre (|x| > separation/2) rotated about the line x = +-separation/2,
// z = z_layer, upwards (towards -z, away from the head) by `inclination` degrees:
//   d = |x| - separation/2 > 0  ->  |x'| = separation/2 + d cos(a),  z' = z - d sin(a).
// Rings become closed polylines of points_per_turn points; points where a winding crosses the
// fold line are inserted, so no segment cuts the fold. Lengths are preserved by the fold.
struct AngledFigure8Params : Figure8Params {
  double inclination = 14.5;  // degrees
};
// Its own option (the figure-of-eight's are Figure8Params').
inline auto options(const AngledFigure8Params*) {
  using P = AngledFigure8Params;
  return option_table<P>("AngledFigure8Params",
                         option("inclination", &P::inclination, "degrees, the outer wing parts"));
}
Coil angled_figure8_coil(const AngledFigure8Params& p);

// The mirror image x -> -x (positions reflected; ring normals and dipole moments, which are
// axial vectors, become (nx, -ny, -nz)): the current circulates the other way round.
Coil mirrored_x(const Coil& coil);

// The coil with the name, source and maximal dI/dt (A/s) that are given: the overrides of a generated coil's
// labels (CLI `coil generate --name --source --didt-max`, Python's name, source, didt_max). Throws InputError
// naming `didt_what` when didt_max is not a positive dI/dt.
Coil labelled(Coil coil, const std::optional<std::string>& name, const std::optional<std::string>& source,
              std::optional<double> didt_max, const std::string& didt_what = "didt_max");

}  // namespace cm::coil
