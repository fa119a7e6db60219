// libFuzzer harness: next-site candidate files, `plan grid` JSON (mapping/candidate_sites.h) (see
// fuzz_support.h; seeds in test/fuzz/corpus/candidates/).
#include "fuzz_support.h"
#include "mapping/candidate_sites.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".json");
  cm::fuzz::expect_input_error_only([&] { cm::mapping::read_candidate_sites({path}); });
  return 0;
}
