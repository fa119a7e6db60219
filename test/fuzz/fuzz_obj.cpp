// libFuzzer harness: Wavefront OBJ meshes through read_mesh (io/read_mesh.h: reader, validation, normals)
// (see fuzz_support.h; seeds in test/fuzz/corpus/obj/).
#include "fuzz_support.h"
#include "io/read_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".obj");
  cm::fuzz::expect_input_error_only([&] { cm::io::read_mesh(path); });
  return 0;
}
