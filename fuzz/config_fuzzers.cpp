// The fuzz targets of the settings YAMLs: RVIO_FUZZ_TARGET 0 `yaml_config`, 1 `estimator_config`
// (fuzz/inputs/config_input.h, estimator_input.h).
#include <cstddef>
#include <cstdint>
#include <string>

#if RVIO_FUZZ_TARGET == 0
#include "inputs/config_input.h"
#else
#include "inputs/estimator_input.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if RVIO_FUZZ_TARGET == 0
  rvio::fuzz::yamlConfigInput(text);
#else
  rvio::fuzz::estimatorConfigInput(text);
#endif
  return 0;
}
