// The fuzz targets of eval's readers: RVIO_FUZZ_TARGET 0 `tum`, 1 `metrics_json`
// (fuzz/inputs/eval_input.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "inputs/eval_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if RVIO_FUZZ_TARGET == 0
  rvio::fuzz::tumInput(text);
#else
  rvio::fuzz::metricsJsonInput(text);
#endif
  return 0;
}
