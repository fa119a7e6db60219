// libFuzzer harness: SimNIBS A-field coils (.nii, gzip data as .nii.gz) through read_coil_nifti
// (coil/coil_nifti.h): header, shape, affine, voxels (see fuzz_support.h; seeds in
// test/fuzz/corpus/coil_nifti/).
#include "coil/coil_nifti.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string path = cm::fuzz::write_temp(data, size, gz ? ".nii.gz" : ".nii");
  cm::fuzz::expect_input_error_only([&] { cm::coil::read_coil_nifti(path); });
  return 0;
}
