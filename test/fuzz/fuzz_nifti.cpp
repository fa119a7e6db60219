// libFuzzer harness: NIfTI-1 images (.nii, gzip data as .nii.gz) through head_from_mri
// (headmodel/head_from_mri.h): header, voxels, surface (see fuzz_support.h; seeds in
// test/fuzz/corpus/nifti/).
#include "fuzz_support.h"
#include "headmodel/head_from_mri.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const std::string path = cm::fuzz::write_temp(data, size, gz ? ".nii.gz" : ".nii");
  cm::fuzz::expect_input_error_only([&] { cm::headmodel::head_from_mri(path); });
  return 0;
}
