#pragma once
// Measured field grids as coils ([Matthaeus2008] §4.4.1: E measured by a robot-held probe on a
// 20 x 20 x 10 grid with 5 mm spacing, in the coil frame): E (V/m) measured at dI/dt `didt` (A/s)
// on a regular coil-frame grid becomes a sampled coil (coil.h SampledPotential) holding
// A = -E / didt per ampere, so that field and map compute E = -dI/dt A for any dI/dt by trilinear
// interpolation (zero outside the grid). The measured field is taken as it is (it includes
// whatever the probe saw; no curl-free or model fit is imposed).
//   CSV: header x,y,z,Ex,Ey,Ez (mm, V/m), one row per node of an axis-aligned grid with equal
//        spacing along x, y, z, in any order, every node exactly once.
//   NIfTI (.nii, .nii.gz): the layout of coil_nifti.h with E (V/m) instead of A.
#include <string>

#include "coil/coil.h"

namespace cm::coil {

// Throws InputError naming the file (and the CSV line) for a missing column, non-finite values, a
// didt that is not finite and > 0, nodes off the lattice (more than 1 % of the spacing), unequal
// spacings, a missing or repeated node, fewer than 2 nodes along an axis, or (NIfTI) the errors of
// read_coil_nifti.
Coil read_measured_grid(const std::string& path, double didt);

}  // namespace cm::coil
