// corticomap <verb> [options]: the command-line face of the library. Exit codes: 0 success,
// 2 bad input (message on stderr, no output file written), 1 internal error.
#include <cstring>
#include <iostream>

#include "core/input_error.h"
#include "io/vtk_polydata.h"
#include "python_verbs.h"
#include "verbs.h"

namespace {

void print_usage() {
  std::cout << "corticomap: TMS coil fields, motor-cortex maps and robotized TMS\n\n"
               "usage: corticomap <verb> [options]   (corticomap <verb> --help for its options)\n\nverbs:\n";
  for (const auto& v : cm::cli::verbs())
    std::cout << "  " << v.name << std::string(12 - std::strlen(v.name), ' ') << v.summary << "\n";
  for (const auto& v : cm::cli::python_verbs())
    std::cout << "  " << v.name << std::string(12 - std::strlen(v.name), ' ') << v.summary << "\n";
  std::cout << "\nUnits: mm, V/m (E), T (B), T*m (A), A/s (dI/dt, default 1e6 = 1 A/us).\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  cm::io::route_vtk_messages();
  std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& v : cm::cli::verbs()) {
    if (v.name != std::string(argv[1])) continue;
    try {
      return v.run(args);
    } catch (const cm::InputError& e) {
      std::cerr << "corticomap " << argv[1] << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "corticomap " << argv[1] << ": internal error: " << e.what() << "\n";
      return 1;
    }
  }
  for (const auto& v : cm::cli::python_verbs())
    if (v.name == std::string(argv[1])) return cm::cli::forward_to_python(argv[1], argv + 2, argc - 2);
  std::cerr << "corticomap: unknown verb '" << argv[1] << "' (corticomap --help lists them)\n";
  return 2;
}
