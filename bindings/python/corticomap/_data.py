"""The shipped data (coils/, robots/): the C++ lookup of core/data_dir.h, told where this package's
environment keeps it. `pip install .` puts it into <prefix>/share/corticomap (the CLI in <prefix>/bin
finds it there too); scripts/setup-venv.sh links it into the development .venv the same way.
CORTICOMAP_DATA_DIR, when set, wins."""
import site
import sys
from pathlib import Path

from . import _corticomap


def _installed_data_directory():
    """share/corticomap under the environment's prefix, else under the user base; "" if neither."""
    for base in (sys.prefix, site.getuserbase()):
        d = Path(base) / "share" / "corticomap"
        if d.is_dir():
            return str(d)
    return ""


_corticomap.core.set_data_directory(_installed_data_directory())
data_directory = _corticomap.core.data_directory
