"""corticomap: TMS coil fields, motor-cortex maps and robotized TMS.
The Python API mirrors the C++ library module by module (lib/<module> <-> corticomap.<module>); each
module is a submodule of the compiled extension (bindings/bind_<module>.cpp), registered here so that
`import corticomap.calibration` works. Results are classes with read-only attributes and to_dict()
(the CLI's JSON keys and units).
Units: mm, V/m (E), T (B), T*m (A), A/s (dI/dt; default 1e6 A/s = 1 A/us).
Frames: ^A T_B maps coordinates in B to A (4x4). Coil frame (SimNIBS): origin at the centre of the
head-facing surface, +z into the head, +y towards the handle.
"""
import sys

from . import _corticomap
from ._corticomap import Coil, InputError
from ._data import data_directory

MODULES = ("core", "io", "coil", "field", "calibration", "robot", "planning", "headsurface", "stats", "mapping",
           "registration", "headmodel", "navigator")
for _name in MODULES:
    globals()[_name] = sys.modules[f"{__name__}.{_name}"] = getattr(_corticomap, _name)
efield, bfield, afield = field.efield, field.bfield, field.afield  # noqa: F821
map = mapping.map  # noqa: A001, F821  (the package's main job: corticomap.map)
from . import emg  # noqa: E402  (pure Python: EMG -> MEP via MNE)

__all__ = ["Coil", "InputError", "data_directory", "efield", "bfield", "afield", "map", "emg", *MODULES]
