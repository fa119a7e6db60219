// libFuzzer harness: gmsh .msh 2.2 ASCII/binary surfaces through read_mesh (io/gmsh_surface.h: tag
// listing, one tag, validation, normals) (see fuzz_support.h; seeds in test/fuzz/corpus/gmsh/).
#include "fuzz_support.h"
#include "io/gmsh_surface.h"
#include "io/read_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".msh");
  cm::fuzz::expect_input_error_only([&] { cm::io::gmsh_triangle_tags(path); });
  cm::fuzz::expect_input_error_only([&] { cm::io::read_mesh(path + ":1002"); });
  return 0;
}
