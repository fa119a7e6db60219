"""Coil fields (corticomap.field <-> lib/field).

efield(coil, points, pose=None, didt=1e6, device="auto", field="exact", head_model="air",
       sphere_centre=None, sphere_radius=None, scalp=None) -> (N, 3) V/m
bfield(coil, points, pose=None, current=1.0, ...) -> (N, 3) T
afield(coil, points, pose=None, current=1.0, ...) -> (N, 3) T*m
points: (N, 3) mm in world coordinates; pose: ^W T_C 4x4 (None: points are in the coil frame).
device: "auto" (OpenCL when a platform exists, else the CPU reference), "cpu" (double) or
"opencl" (float). field: "exact" elements or "grid" (1.5 mm trilinear table, exact outside it).
head_model: "air" or "sphere" (total E in a homogeneous sphere: sphere_centre + sphere_radius in mm,
or scalp (M, 3) vertices for a local fit under the coil; exact field only).
The GIL is released while computing; float64 C-contiguous input is used without copying.
"""
from ._corticomap import field as _field

efield = _field.efield
bfield = _field.bfield
afield = _field.afield
benchmark = _field.benchmark
opencl_available = _field.opencl_available

__all__ = ["efield", "bfield", "afield", "benchmark", "opencl_available"]
