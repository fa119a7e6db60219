// libFuzzer harness: Localite TriggerMarkers / InstrumentMarkers XML (navigator/localite_xml.h) in each
// frame that needs no T1, and the tracked-records step (see fuzz_support.h; seeds in
// test/fuzz/corpus/localite/).
#include "fuzz_support.h"
#include "navigator/localite_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cm::fuzz::write_temp(data, size, ".xml");
  for (auto frame : {cm::navigator::LocaliteFrame::Auto, cm::navigator::LocaliteFrame::Lps})
    cm::fuzz::expect_input_error_only([&] {
      cm::navigator::LocaliteOptions o;
      o.frame = frame;
      const auto s = cm::navigator::read_localite_xml(path, o);
      cm::navigator::tracked_records(s, Eigen::MatrixXd::Ones(Eigen::Index(s.pulses.size()), 1), {"APB"});
    });
  return 0;
}
