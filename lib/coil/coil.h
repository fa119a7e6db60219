#pragma once
// A TMS coil as a set of current elements in the coil frame (SimNIBS convention: origin at the
// centre of the head-facing surface, +z into the head, +y towards the handle, windings at z <= 0;
// mm). Weights are ampere-turns per ampere of stimulator current, so fields scale with current.
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cm::coil {

// Straight filament from a to b (mm).
struct Segment {
  Eigen::Vector3d a, b;
  double weight = 1.0;
};

// Circular filament: centre (mm), unit normal (current runs counter-clockwise about it for
// weight > 0), radius (mm).
struct Ring {
  Eigen::Vector3d centre, normal;
  double radius = 0.0;
  double weight = 1.0;
};

// Point magnetic dipole: position (mm), moment (A*m^2 per ampere).
struct Dipole {
  Eigen::Vector3d position, moment;
};

// A coil given by its vector potential per ampere sampled on a regular, axis-aligned coil-frame
// grid instead of current elements (SimNIBS .nii.gz coils [Madsen2015], measured E grids): node
// (i, j, k) at origin + spacing (i, j, k) mm, 4 floats per node (Ax, Ay, Az, 0; T*m per A), x
// fastest. E = -dI/dt A by trilinear interpolation; zero outside the grid, as SimNIBS does.
struct SampledPotential {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double spacing = 1;  // mm
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> values;
};

struct Coil {
  std::string name;
  std::string source;  // where the geometry comes from (paper, data sheet, file)
  std::vector<Segment> segments;
  std::vector<Ring> rings;
  std::vector<Dipole> dipoles;
  std::optional<double> didt_max;                     // A/s, when the file states it
  std::vector<std::string> notes;                     // what a reader did to the data (deformations applied, ...)
  std::shared_ptr<const SampledPotential> potential;  // sampled coils (no elements)

  size_t element_count() const { return segments.size() + rings.size() + dipoles.size(); }
};

// Throws InputError naming `source` (file or generator) and the element when the coil has no
// elements (and no sampled potential; a sampled coil must have no elements, nx, ny, nz >= 2, a
// spacing > 0, 4 finite floats per node), a non-finite or out-of-range coordinate (limits::kMaxCoordinateMm), a zero,
// non-finite or overflowing weight/moment (|w| > limits::kMaxCoilWeight), a ring with a zero normal or a non-positive
// radius, or more than limits::kMaxCoilElements elements. Every coil reader, the generators and the Python constructors
// call it, so no field is ever computed from such a coil.
void validate_coil(const Coil& coil, const std::string& source);

// Appends b's elements to a (for composing wings, layers).
void append(Coil& a, const Coil& b);

// The same coil moved by a rigid transform T (coil frame -> new frame).
Coil transformed(const Coil& coil, const Eigen::Matrix4d& T);

}  // namespace cm::coil
