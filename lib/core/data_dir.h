#pragma once
// Where corticomap's shipped data lives (coils/, robots/): one lookup for the library, the CLI,
// the viewer and the Python package. No source path is compiled in. The first that applies:
//  1. the environment variable CORTICOMAP_DATA_DIR (an error when it names no directory);
//  2. the folder given to set_data_directory() (the Python package passes the installed one);
//  3. <folder of the running program>/../share/corticomap: an installed program
//     (`cmake --install`: PREFIX/bin + PREFIX/share/corticomap; `pip install .`: the venv's
//     bin/ + share/corticomap) and the build tree (build/bin + build/share/corticomap, staged by
//     CMake);
//  4. the data folder of the install prefix configured at build time
//     (CMAKE_INSTALL_FULL_DATADIR/corticomap), for libraries linked into other programs.
#include <string>

namespace cm {

// The data folder; throws InputError listing the places looked in when none exists.
std::string data_directory();

// A file or folder inside data_directory(), e.g. data_path("coils/MagStim-70.json").
std::string data_path(const std::string& relative);

// Sets the folder of step 2 (an empty string clears it).
void set_data_directory(const std::string& dir);

}  // namespace cm
