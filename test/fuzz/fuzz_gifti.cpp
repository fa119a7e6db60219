// libFuzzer harness: GIFTI surfaces through read_mesh (io/gifti_surface.h), with and without the transform;
// gzip data as .gii.gz (see fuzz_support.h; seeds in test/fuzz/corpus/gifti/).
#include "fuzz_support.h"
#include "io/read_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string path = cm::fuzz::write_temp(data, size, gz ? ".gii.gz" : ".gii");
  for (bool transform : {false, true})
    cm::fuzz::expect_input_error_only([&] { cm::io::read_mesh(path, cm::io::MeshReadOptions{transform}); });
  return 0;
}
