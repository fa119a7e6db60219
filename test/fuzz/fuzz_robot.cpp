// libFuzzer harness: robot description JSON (robot/robot_model.h) (see fuzz_support.h; seeds in
// test/fuzz/corpus/robot/).
#include "fuzz_support.h"
#include "robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cm::fuzz::expect_input_error_only([&] { cm::robot::parse_robot_json(cm::fuzz::text(data, size), "fuzz.json"); });
  return 0;
}
