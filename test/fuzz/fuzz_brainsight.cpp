// libFuzzer harness: Brainsight exported text (navigator/brainsight_text.h) and the tracked-records
// step (see fuzz_support.h; seeds in test/fuzz/corpus/brainsight/).
#include "fuzz_support.h"
#include "navigator/brainsight_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".txt");
  cm::fuzz::expect_input_error_only([&] {
    const auto s = cm::navigator::read_brainsight_text(path);
    cm::navigator::tracked_records(s);
  });
  return 0;
}
