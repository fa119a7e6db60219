// libFuzzer harness: VTK XML polydata: meshes through read_mesh and map arrays through read_vtp_arrays
// (io/) (see fuzz_support.h; seeds in test/fuzz/corpus/vtp/).
#include "fuzz_support.h"
#include "io/read_mesh.h"
#include "io/vtp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".vtp");
  cm::fuzz::expect_input_error_only([&] { cm::io::read_mesh(path); });
  cm::fuzz::expect_input_error_only([&] { cm::io::read_vtp_arrays(path); });
  return 0;
}
