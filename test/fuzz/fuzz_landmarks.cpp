// libFuzzer harness: landmark (named point pair) and digitised point files (registration/landmark_file.h)
// (see fuzz_support.h; seeds in test/fuzz/corpus/landmarks/).
#include "fuzz_support.h"
#include "registration/landmark_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".csv");
  cm::fuzz::expect_input_error_only([&] { cm::registration::read_named_point_pairs(path); });
  cm::fuzz::expect_input_error_only([&] { cm::registration::read_xyz_points(path); });
  return 0;
}
